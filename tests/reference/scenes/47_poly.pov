// poly, cubic and quartic: the manual's quartic torus (with sturm), a cubic monkey saddle cut
// by a box, an order-6 rounded cube, and a piriform
// (4x^4 - 4x^3 + y^2 + z^2 = 0) cut by a plane.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.3, 0> angle 50 }
light_source { <5, 10, -6>, rgb 1 }
background { rgb <0.4, 0.5, 0.7> }
plane { y, -1 pigment { checker rgb 1, rgb 0.4 } }
quartic {
  < 1,   0,   0,   0,   2,   0,   0,   2,   0,
  -104,   0,   0,   0,   0,   0,   0,   0,   0,
  0,   0,   1,   0,   0,   2,   0,  56,   0,
  0,   0,   0,   1,   0, -104,  0, 784 >
  sturm
  scale 0.12 rotate <-50, 0, 20> translate <-2.7, 0.4, 0.5>
  pigment { rgb <1, 0.4, 0.3> } finish { phong 0.6 } }
// y - x^3 + 3 x z^2 (inside below the saddle y = x^3 - 3 x z^2): A1 (x^3), A8 (x z^2), A16 (y).
intersection {
  cubic { <-1, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0> }
  box { -1, 1 }
  translate <0, 0.2, 0> pigment { rgb <0.3, 0.9, 0.4> } finish { specular 0.5 } }
// x^6 + y^6 + z^6 - 1: A1, A57 (y^6), A78 (z^6) and A84 (the constant) of 84.
poly { 6, <1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
          0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
          0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0,
          0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, -1>
  scale 0.8 rotate <0, 30, 0> translate <2.4, 0, 0.6>
  pigment { rgb <0.4, 0.5, 1> } finish { phong 0.5 } }
// 4x^4 - 4x^3 + y^2 + z^2: A1, A4, A26 (y^2) and A33 (z^2) of 35.
intersection {
  quartic { <4, 0, 0, -4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0> }
  plane { z, 0.05 }
  rotate <0, 0, 90> scale 1.6 translate <0.3, -0.6, -2.4>
  pigment { rgb <0.9, 0.8, 0.3> } finish { phong 0.4 } }
