// Interior fading: clear boxes and spheres (filter and transmit, ior 1 and 1.5) whose
// interiors fade with distance: fade_power 1 and 2 with a fade colour, the exponential
// fade_power 1001, and one fading object seen through another.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 2.5, -7> look_at <0, 0.8, 0> }
light_source { <-4, 8, -6>, rgb 1 }
background { rgb <0.8, 0.85, 0.9> }

plane { y, 0 pigment { checker rgb 1 rgb <0.2, 0.3, 0.5> } }
box { <-3.2, 0, -1>, <-1.6, 1.6, 1>
  pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 }
  interior { fade_distance 0.8 fade_power 2 fade_color <0.8, 0.3, 0.1> } }
sphere { <0, 1, 0>, 1
  pigment { rgbt <1, 1, 1, 1> } finish { ambient 0 diffuse 0 phong 0.8 }
  interior { ior 1.5 fade_distance 1 fade_power 1 fade_color rgb <0.1, 0.5, 0.9> } }
box { <1.6, 0, -1>, <3.2, 1.6, 1>
  pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { ambient 0.02 diffuse 0.1 }
  interior { ior 1.2 fade_distance 1.5 fade_power 1001 fade_colour <0.2, 0.9, 0.4> } }
sphere { <-1, 0.4, -2.2>, 0.4
  pigment { rgbt <1, 0.9, 0.8, 0.9> }
  interior { fade_distance 0.3 fade_power 3 } }
sphere { <1, 0.4, -2.2>, 0.4
  pigment { rgbf <1, 1, 1, 1> }
  interior { ior 1.33 fade_distance 0.5 fade_power 2 fade_color rgb <1, 0.2, 0.2> } }
