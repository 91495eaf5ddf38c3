// The bunny (point set in pssray, mesh2 in POV-Ray) on a floor under one light, phong.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "bunny_object.inc"
camera { location <0.2, 1.4, -3.2> look_at <0, 0.7, 0> angle 36 }
light_source { <-4, 7, -5>, rgb 1 }
background { rgb <0.5, 0.62, 0.8> }
plane { y, 0 pigment { rgb <0.85, 0.85, 0.8> } }
object { Bunny
  pigment { rgb <0.9, 0.75, 0.6> } finish { phong 0.6 phong_size 60 }
  translate <0.02, -0.033, 0> scale 9 }
