// The bunny cut by a box and with a sphere taken out: CSG on the scanned surface.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "bunny_object.inc"
camera { location <0.6, 1.5, -3.0> look_at <0, 0.7, 0> angle 36 }
light_source { <-4, 7, -5>, rgb 1 }
background { rgb <0.5, 0.62, 0.8> }
plane { y, 0 pigment { rgb <0.85, 0.85, 0.8> } }
difference {
  object { Bunny translate <0.02, -0.033, 0> scale 9 }
  box { <-1, 0.8, -1>, <1, 2, 0> }
  sphere { <-0.35, 0.55, -0.3>, 0.25 }
  pigment { rgb <0.9, 0.75, 0.6> } finish { phong 0.6 phong_size 60 }
}
