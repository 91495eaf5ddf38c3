// focal blur: aperture, focal_point on the sphere, blur_samples min, max, confidence, variance (a declared camera moved by a transform).
#version 3.7;
global_settings { assumed_gamma 1 }
#declare Cam = camera { location <0, 1.5, -3.5> look_at <0, 1, 0> aperture 0.4 focal_point <0, 1, 0> blur_samples 8, 64 confidence 0.95 variance 1/2000 }
camera { Cam translate x * 0.3 }
light_source { <3, 6, -4> rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.7, 0.5>] [1 rgb <0.2, 0.4, 1>] } } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } }
sphere { <0, 1, 0>, 0.8 pigment { rgb <1, 0.3, 0.2> } }
box { <-3, 0, -4>, <-2, 2, -3> pigment { rgb <0.2, 1, 0.3> } }
box { <2, 0, -4>, <3, 2, -3> pigment { rgb <0.3, 0.3, 1> } }
