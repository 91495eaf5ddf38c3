// A glass bunny before a mirror sphere, on a checker floor.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
#include "bunny_object.inc"
camera { location <0.2, 1.4, -3.2> look_at <0, 0.7, 0> angle 40 }
light_source { <-4, 7, -5>, rgb 1 }
background { rgb <0.5, 0.62, 0.8> }
plane { y, 0 pigment { checker rgb <0.9, 0.9, 0.86>, rgb <0.2, 0.22, 0.28> scale 0.5 } }
sphere { <0.9, 0.7, 1.6>, 0.7 pigment { rgb 0.05 } finish { reflection 0.85 ambient 0 diffuse 0.1 phong 0.5 } }
object { Bunny
  pigment { rgbf <0.92, 0.97, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.8 phong_size 120 reflection 0.05 }
  interior { ior 1.45 }
  translate <0.02, -0.033, 0> scale 9 }
