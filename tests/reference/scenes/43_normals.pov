// Normals: continuous patterns' slopes (gradient, onion, radial with frequency), bump size,
// scale, accuracy, no_bump_scale, slope_map, a checker list of normals, normal_map; seen
// through diffuse light, highlights, reflection and refraction.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -7> look_at <0, 0.8, 0> }
light_source { <-4, 8, -5>, rgb 1 }
background { rgb <0.3, 0.4, 0.6> }

plane { y, 0 pigment { checker rgb 0.85 rgb 0.55 scale 2 } finish { phong 0.5 }
  normal { gradient x 0.6 scale 0.7 } }
sphere { <-2.2, 1, 0>, 1 pigment { rgb <0.9, 0.4, 0.2> } finish { phong 0.8 phong_size 60 }
  normal { onion 0.8 scale 0.3 } }
sphere { <0, 1, 0.5>, 1 pigment { rgb <0.3, 0.7, 0.4> } finish { specular 0.6 reflection 0.25 }
  normal { radial 1 frequency 12 } }
sphere { <2.2, 1, 0>, 1 pigment { rgbf <0.9, 0.9, 1, 0.9> } finish { phong 0.6 } interior { ior 1.5 }
  normal { gradient y 0.8 slope_map { [0, <0, 1>] [0.5, <1, 0>] [1, <0, -1>] } scale 0.25 } }
box { <-1.6, 0, -2.6>, <-0.6, 0.6, -1.6> pigment { rgb <0.8, 0.8, 0.3> } finish { phong 0.4 }
  normal { checker normal { gradient x 1 }, normal { gradient z 1.5 } scale 0.25 } }
sphere { <1, 0.5, -2.1>, 0.5 pigment { rgb <0.5, 0.5, 0.9> } finish { phong 0.7 }
  normal { gradient x normal_map { [0 gradient y 2 scale 0.1] [1 onion 1 scale 0.2] } } }
sphere { <-0.2, 0.3, -3>, 0.3 pigment { rgb 0.9 } finish { phong 0.5 }
  normal { gradient z 1 scale 0.2 accuracy 0.05 no_bump_scale } }
