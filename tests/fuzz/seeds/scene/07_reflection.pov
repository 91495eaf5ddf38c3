// Reflection: a mirror sphere and a tinted partial mirror on a checker floor, two facing
// mirror walls with a low max_trace_level (the deep bounces end black), coloured reflection.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 4 }

camera { location <0.3, 2, -6> look_at <0, 0.8, 0> }
light_source { <-4, 8, -5>, rgb 1 }
background { rgb <0.3, 0.5, 0.8> }

plane { y, 0
  pigment { checker rgb <0.9, 0.9, 0.9> rgb <0.15, 0.15, 0.15> }
  finish { reflection 0.15 } }
sphere { <-1.2, 1, 0.5>, 1
  pigment { rgb 0 }
  finish { ambient 0 diffuse 0 reflection 0.95 phong 0.8 phong_size 90 } }
sphere { <1.3, 0.7, -0.3>, 0.7
  pigment { rgb <0.8, 0.3, 0.2> }
  finish { diffuse 0.5 reflection rgb <0.2, 0.5, 0.9> } }
sphere { <0.3, 0.35, -1.6>, 0.35 pigment { rgb <0.2, 0.9, 0.3> } }
// two facing mirror walls (left and right): the corridor of reflections dies at level 4
box { <-3.2, 0, -5>, <-3, 3, 4> pigment { rgb <0.1, 0.1, 0.1> } finish { ambient 0 diffuse 0.2 reflection 0.9 } }
box { < 3, 0, -5>, < 3.2, 3, 4> pigment { rgb <0.1, 0.1, 0.1> } finish { ambient 0 diffuse 0.2 reflection 0.9 } }
