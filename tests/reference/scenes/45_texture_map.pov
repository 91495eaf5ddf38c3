// Patterned textures: texture_map (each entry shaded in full: its own finish, reflection,
// normal, transparency, then blended), a checker of textures, a texture_map inside a layer
// stack's entry, shadows through a patterned transparent texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 0.9, 0> }
light_source { <-4, 8, -5>, rgb 1 }
background { rgb <0.3, 0.4, 0.6> }

#declare Shiny = texture { pigment { rgb <0.1, 0.2, 0.6> } finish { reflection 0.5 phong 0.8 } }
#declare Matte = texture { pigment { rgb <0.9, 0.6, 0.2> } finish { diffuse 0.8 } normal { gradient y 0.6 scale 0.15 } }

plane { y, 0 texture { checker texture { pigment { rgb 0.9 } } texture { Shiny } } }
sphere { <-2.2, 1, 0>, 1
  texture { gradient x texture_map { [0 Matte] [0.3 Matte] [0.7 Shiny] [1 Shiny] } scale 2 translate -1 } }
sphere { <0, 1, 0.5>, 1
  texture { onion texture_map { [0.2 pigment { rgbt <1, 1, 1, 1> }] [0.8 Matte] } scale 0.5 } }
sphere { <2.2, 1, 0>, 1
  texture { checker
    texture { pigment { rgbf <1, 0.5, 0.5, 0.8> } finish { phong 0.7 } }
    texture { pigment { rgb <0.2, 0.8, 0.3> } }
    scale 0.5 }
  interior { ior 1.3 } }
box { <-1.4, 0, -2.6>, <-0.4, 0.8, -1.6>
  texture { gradient y texture_map { [0 pigment { rgbt <1, 0.2, 0.2, 0.7> }] [1 pigment { rgbf <0.2, 0.2, 1, 0.7> }] } scale 0.8 } }
