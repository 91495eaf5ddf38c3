// quadric: an ellipsoid with mixed terms cut by a box, an infinite cylinder capped by planes,
// a paraboloid, a hyperboloid of one sheet (inside on both sides of its throat along the axis).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.5, 0> angle 50 }
light_source { <5, 10, -6>, rgb 1 }
background { rgb <0.4, 0.5, 0.7> }
plane { y, -1 pigment { checker rgb 1, rgb 0.4 } }
intersection {
  quadric { <0.45, 1, 1>, <0.3, 0, 0>, <0, 0, 0>, -1 } box { -2, <2, 0.6, 2> }
  translate <-2.6, 0.2, 0> pigment { rgb <1, 0.4, 0.3> } finish { phong 0.6 } }
intersection {
  quadric { <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -0.36 } plane { y, 1.5 } plane { -y, 1 }
  translate <-0.6, 0, 0.5> pigment { rgb <0.3, 0.9, 0.4> } finish { phong 0.6 } }
intersection {
  quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0 } plane { y, 1.5 }
  translate <1.2, -1, 0> pigment { rgb <0.4, 0.5, 1> } finish { specular 0.5 } }
intersection {
  quadric { <4, -1, 4>, <0, 0, 0>, <0, 0, 0>, -1 } box { <-1, -1, -1>, <1, 1.5, 1> }
  translate <3.2, 0, 1> pigment { rgb <0.9, 0.8, 0.3> } finish { phong 0.4 } }
