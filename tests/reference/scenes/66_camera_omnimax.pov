// omnimax camera: 4:3 vectors, so the polar centre sits below the image centre.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { omnimax location <0, 1.5, -3> look_at <0, 1, 0> right x * 1.33 }
light_source { <3, 6, -4> rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.7, 0.5>] [1 rgb <0.2, 0.4, 1>] } } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } }
sphere { <0, 1, 0>, 0.8 pigment { rgb <1, 0.3, 0.2> } }
box { <-3, 0, -4>, <-2, 2, -3> pigment { rgb <0.2, 1, 0.3> } }
box { <2, 0, -4>, <3, 2, -3> pigment { rgb <0.3, 0.3, 1> } }
