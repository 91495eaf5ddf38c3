// Sweeps and revolutions: a linear prism with a hole (even-odd sub-shapes), a conic Bezier
// prism, an open cubic prism cut by a box, a quadratic lathe, a sor, a superellipsoid, and
// text (timrom.ttf) carved out of a box and standing on its own, a linear sphere_sweep.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.6, 0> angle 55 }
light_source { <4, 10, -7>, rgb 1 }
background { rgb <0.4, 0.5, 0.7> }
plane { y, -1 pigment { checker rgb 1, rgb 0.4 } }
prism { linear_sweep linear_spline -1, 0.2, 10,
  <-1,-1>, <1,-1>, <1,1>, <-1,1>, <-1,-1>, <-0.4,-0.4>, <0.4,-0.4>, <0.4,0.4>, <-0.4,0.4>, <-0.4,-0.4>
  rotate y*20 translate <-3.4, 0, 1.5> pigment { rgb <1, 0.4, 0.3> } finish { phong 0.5 } }
prism { conic_sweep bezier_spline 0.4, 1, 8,
  <0,-1>, <1.4,-1>, <1.4,1>, <0,1>, <0,1>, <-1.4,1>, <-1.4,-1>, <0,-1>
  scale <1, -1.8, 1> translate <-0.9, 0.8, 1.8> pigment { rgb <0.3, 0.9, 0.4> } finish { phong 0.5 } }
intersection {
  prism { cubic_spline -1, 0.6, 7, <0.8,-0.2>, <0,-1>, <0.9,0>, <0,1>, <-0.9,0>, <0,-1>, <0.9,0> open }
  box { <-2, -2, -2>, <2, 2, 0.3> }
  translate <1.3, 0, 2.2> pigment { rgb <0.9, 0.8, 0.3> } finish { phong 0.5 } }
lathe { quadratic_spline 6, <0,-1>, <0,-1>, <0.8,-0.6>, <0.3,0.3>, <0.6,1.2>, <0,1.4>
  translate <3.4, 0, 1.6> pigment { rgb <0.4, 0.5, 1> } finish { specular 0.6 } }
sor { 6, <0,-1.2>, <0.5,-1>, <0.7,-0.4>, <0.3,0.2>, <0.5,0.9>, <0.3,1.2>
  translate <-2.4, 0, -1.6> pigment { rgb <0.9, 0.5, 0.9> } finish { phong 0.5 } }
superellipsoid { <0.3, 0.6> scale 0.6 translate <2.5, -0.4, -1.5> pigment { rgb <0.3, 0.8, 0.9> } finish { phong 0.5 } }
difference {
  box { <-0.1, -0.1, 0.05>, <1.6, 0.8, 0.6> }
  text { ttf "timrom.ttf" "Ps" 1, 0 }
  rotate x*-30 translate <-0.6, -0.9, -2.4> pigment { rgb <1, 0.7, 0.4> } finish { phong 0.3 } }
text { ttf "timrom.ttf" "Sweep" 0.3, <0.05, 0, 0> scale 0.9 translate <-1.4, 2.4, 2> pigment { rgb <0.8, 0.2, 0.2> } }
sphere_sweep { linear_spline 4, <-3.5,-0.7,3.6>, 0.25, <-2,0.4,3.8>, 0.45, <0,0,4.2>, 0.2, <2,0.8,4>, 0.35
  pigment { rgb <0.6, 0.9, 0.5> } finish { phong 0.5 } }
