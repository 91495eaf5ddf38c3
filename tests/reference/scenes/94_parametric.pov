// parametric: a sphere in a sphere container with precompute, the templates' twisted
// ribbon in a box container, a screw clipped by its box container, a parametric sphere in a
// union with a box, and one in an intersection, which POV-Ray refuses ("Patch objects not
// allowed in intersection") and then renders nothing of.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -9> look_at <0, 0.2, 0> angle 50 }
light_source { <5, 10, -6>, rgb 1 }
light_source { <-6, 4, -3>, rgb 0.4 }
background { rgb <0.4, 0.5, 0.7> }
plane { y, -1.4 pigment { checker rgb 1, rgb 0.4 } }
#declare Ball = parametric {
  function { sin(u) * cos(v) }
  function { sin(u) * sin(v) }
  function { cos(u) }
  <0, 0>, <pi, 2 * pi>
  contained_by { sphere { 0, 1.1 } }
  max_gradient 1.5
  accuracy 0.002
  precompute 12 x, y, z
}
object { Ball translate <-2.6, 0.4, 0> pigment { rgb <1, 0.4, 0.3> } finish { phong 0.6 } }
parametric {
  function { u * v * sin(15 * v) },
  function { v },
  function { u * v * cos(15 * v) }
  <0, 0>, <1, 1>
  contained_by { box { <-1, -1, -1>, <1, 1, 1> } }
  max_gradient 5
  accuracy 0.005
  rotate 180 * x translate <0, 1, 0> scale 1.3
  pigment { rgb <0.3, 0.9, 0.4> } finish { specular 0.5 } }
parametric {
  function { 0.4 * cos(v) * (1 + 0.3 * u) }
  function { 0.25 * v }
  function { 0.4 * sin(v) * (1 + 0.3 * u) }
  <0, -8>, <1, 8>
  contained_by { box { <-0.8, -1.5, -0.8>, <0.8, 1.5, 0.8> } }
  max_gradient 1
  accuracy 0.002
  translate <2.6, 0.3, 0>
  pigment { rgb <0.4, 0.5, 1> } finish { phong 0.5 } }
intersection {
  object { Ball }
  box { <-2, -0.5, -2>, <2, 2, 2> }
  translate <-1.3, -0.3, -2.6>
  pigment { rgb <0.9, 0.8, 0.3> } }
union {
  object { Ball }
  box { <-0.3, -1.2, -1.2>, <0.3, -0.6, 0.3> }
  rotate <0, -30, 0> translate <1.3, -0.3, -2.6>
  pigment { rgb <0.8, 0.4, 0.9> } }
