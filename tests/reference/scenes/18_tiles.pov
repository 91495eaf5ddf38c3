// tiles { texture { A } tile2 texture { B } }: POV-Ray's old checker of two textures, which is
// checker texture { B } texture { A } (measured), each side's textures layered, moved by the
// texture's transforms.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -5> look_at <0, 0, 0> }
light_source { <-3, 8, -6> rgb 1 }
plane { y, -1
  texture {
    tiles {
      texture { pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.8 } }
      tile2
      texture { pigment { rgb <0.2, 0.3, 0.9> } }
      texture { pigment { gradient x color_map { [0 rgbt <1, 1, 1, 1>] [1 rgbt <1, 1, 1, 0>] } scale 0.5 } }
    }
    scale 0.8 rotate 30 * y translate 0.3 * x
  }
}
box { -0.8, 0.8 rotate <20, 30, 0>
  texture { tiles { texture { pigment { rgb 1 } } tile2 texture { pigment { rgb <0.1, 0.6, 0.2> } } } scale 0.4 }
}
