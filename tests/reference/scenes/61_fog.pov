// Constant fog with a filtering, transmitting colour over a sky and transparent objects, and
// a second constant fog layered on it; reflections see the fog too; a light dimmed by the fog
// on its way (media_attenuation).
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 6 }
camera { location <0, 1.5, -6> look_at <0, 0.8, 0> angle 60 }
light_source { <4, 8, -5> rgb 1 }
light_source { <-8, 3, 2> rgb 3 media_attenuation on }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.6, 0.3>] [1 rgb <0.2, 0.3, 0.9>] } } }
fog { distance 8 rgbft <0.7, 0.75, 0.8, 0.3, 0.1> }
fog { fog_type 1 distance 30 color rgb <0.3, 0, 0> }
plane { y, 0 pigment { checker rgb 1 rgb 0.2 } }
sphere { <-1.5, 1, 2>, 1 pigment { rgbt <0.9, 0.9, 1, 0.7> } }
sphere { <1.5, 1, 6>, 1 pigment { rgb <1, 0.3, 0.2> } finish { reflection 0.5 } }
box { <-0.5, 0, 12>, <0.5, 3, 13> pigment { rgb <0.2, 1, 0.3> } }
