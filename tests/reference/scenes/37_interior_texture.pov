// interior_texture: the texture of a surface seen from inside. A sphere clipped open shows
// its interior_texture inside; a sphere with clear stripes shows its interior_texture on the
// back half seen through them, and its shadow is filtered by both; a box without one shows
// its texture on both sides.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -7> look_at <0, 0.9, 0> }
light_source { <-3, 9, -5>, rgb 1 }
background { rgb <0.7, 0.8, 0.9> }

plane { y, 0 pigment { rgb 1 } }
sphere { <-1.6, 1, 0>, 1
  texture { pigment { rgb <0.5, 0.4, 1> } }
  interior_texture { pigment { rgb <1, 0.7, 0> } finish { phong 0.6 } }
  clipped_by { box { <-3, 1.2, -3>, <0, 3, 0> inverse } } }
sphere { <1.3, 1, 0>, 1
  texture { pigment { gradient y color_map { [0 rgb <1, 1, 1>] [0.5 rgb <1, 1, 1>] [0.5 rgbt <1, 1, 1, 1>] [1 rgbt <1, 1, 1, 1>] } scale 0.4 } }
  interior_texture { pigment { gradient y color_map { [0 rgbf <0.2, 0.9, 0.3, 0.6>] [0.5 rgbf <0.2, 0.9, 0.3, 0.6>] [0.5 rgbt <1, 1, 1, 1>] [1 rgbt <1, 1, 1, 1>] } scale 0.4 } } }
box { <-0.5, 0, -2.2>, <0.5, 0.6, -1.2> pigment { rgb <0.9, 0.3, 0.3> }
  clipped_by { plane { -z, 1.4 } } }
