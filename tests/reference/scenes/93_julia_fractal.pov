// julia_fractal: quaternion sqr and cube, hypercomplex sqr and cube (which POV-Ray
// iterates as sqr, measured), a slice of another 3-D space, and a fractal cut by a box in an
// intersection (a solid in CSG).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -9> look_at <0, 0.2, 0> angle 52 }
light_source { <5, 10, -6>, rgb 1 }
light_source { <-6, 4, -3>, rgb 0.4 }
background { rgb <0.4, 0.5, 0.7> }
plane { y, -1.4 pigment { checker rgb 1, rgb 0.4 } }
julia_fractal {
  <-0.083, 0.0, -0.83, -0.025>
  quaternion sqr max_iteration 8 precision 15
  translate <-2.7, 0.6, 0>
  pigment { rgb <1, 0.4, 0.3> } finish { phong 0.6 } }
julia_fractal {
  <-0.03, 0.5, -0.2, -0.5>
  quaternion cube max_iteration 8 precision 20
  scale 1.3 translate <0, 0.8, 0>
  pigment { rgb <0.3, 0.9, 0.4> } finish { specular 0.5 } }
julia_fractal {
  <-0.745, 0, 0.113, 0.05>
  hypercomplex sqr max_iteration 9 precision 20
  rotate <135, -30, 0> translate <2.7, 0.6, 0>
  pigment { rgb <0.4, 0.5, 1> } finish { phong 0.5 } }
julia_fractal {
  <0.2, 0.1, 0.59, -0.2>
  hypercomplex cube max_iteration 7 precision 20
  scale 0.7 rotate <83, 0, -70> translate <-2.4, -0.5, -2.4>
  pigment { rgb <0.9, 0.8, 0.3> } }
julia_fractal {
  <-0.2, 0.6, 0.2, 0.0>
  quaternion sqr max_iteration 7 precision 20
  slice <0.2, 0.1, 0.3, 1>, 0.2
  translate <0.2, -0.5, -2.6>
  pigment { rgb <0.9, 0.5, 0.8> } }
intersection {
  julia_fractal { <-0.083, 0.0, -0.83, -0.025> max_iteration 8 precision 20 }
  box { <-2, -2, -0.1>, <2, 2, 2> }
  rotate <0, -30, 0> translate <2.4, -0.5, -2.4>
  pigment { rgb <0.8, 0.4, 0.9> } finish { phong 0.4 } }
