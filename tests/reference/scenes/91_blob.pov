// blob: the manual's three spheres, a negative component denting a cylinder component, the
// legacy `component` form, a component scaled into an ellipsoid with its own texture, and a
// blob cut by a box in an intersection (every crossing).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.3, 0> angle 50 }
light_source { <5, 10, -6>, rgb 1 }
background { rgb <0.4, 0.5, 0.7> }
plane { y, -1 pigment { checker rgb 1, rgb 0.4 } }
blob {
  threshold 0.6
  sphere { <.75, 0, 0>, 1, 1 }
  sphere { <-.375, .64952, 0>, 1, 1 }
  sphere { <-.375, -.64952, 0>, 1, 1 }
  scale 0.7 rotate <0, 0, 20> translate <-2.6, 0.4, 0>
  pigment { rgb <1, 0.4, 0.3> } finish { phong 0.6 } }
blob {
  threshold 0.5
  cylinder { <-1, 0, 0>, <1, 0, 0>, 0.8, 2 }
  sphere { <0, 0.55, -0.2>, 0.6, strength -2 }
  component 1.5, 0.7, <0, -0.5, 0>
  rotate <0, 30, 0> translate <0, 0, 0.5>
  pigment { rgb <0.3, 0.9, 0.4> } finish { specular 0.5 } }
blob {
  threshold 0.4
  sphere { 0, 1, 1 scale <1.4, 0.6, 0.6> pigment { rgb <0.4, 0.5, 1> } }
  sphere { <0, 0.5, 0>, 0.8, 1 pigment { rgb <1, 1, 0.3> } }
  translate <2.5, 0, 0>
  pigment { rgb <0.9, 0.3, 0.9> } }
intersection {
  blob { threshold 0.3 sphere { <-0.4, 0, 0>, 1, 1 } sphere { <0.4, 0, 0>, 1, 1 } }
  box { <-2, -2, -2>, <2, 2, 0> }
  rotate <0, -40, 0> translate <-0.9, -0.2, -2.6>
  pigment { rgb <0.9, 0.8, 0.3> } }
