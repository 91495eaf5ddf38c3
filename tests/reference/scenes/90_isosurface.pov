// isosurface: a torus of functions.inc's internal f_torus in the default box container, a
// sphere cut by its box container (the container's face seen where it cuts the solid), an
// open one (no container face: the inside shows), a sphere container with a threshold, and
// an isosurface in a difference (every crossing found, not only the first).
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.3, 0> angle 50 }
light_source { <5, 10, -6>, rgb 1 }
background { rgb <0.4, 0.5, 0.7> }
plane { y, -1 pigment { checker rgb 1, rgb 0.4 } }
isosurface {
  function { f_torus(x, y, z, 0.7, 0.25) }
  max_gradient 1.2
  rotate <-60, 0, 0> translate <-2.6, 0.2, 0>
  pigment { rgb <1, 0.4, 0.3> } finish { phong 0.6 } }
isosurface {
  function { x*x + y*y + z*z - 1.2 }
  contained_by { box { -0.9, 0.9 } }
  max_gradient 3.2
  rotate <20, 30, 0> translate <0, 0.1, 0>
  pigment { rgb <0.3, 0.9, 0.4> } finish { specular 0.5 } }
isosurface {
  function { x*x + y*y + z*z - 1.2 }
  contained_by { box { -0.9, 0.9 } }
  max_gradient 3.2
  open
  rotate <20, -30, 0> translate <2.5, 0.1, 0>
  pigment { rgb <0.4, 0.5, 1> } finish { phong 0.5 } }
isosurface {
  function { sqrt(x*x + z*z) + 0.4 * sin(4 * y) }
  threshold 0.5
  contained_by { sphere { 0, 0.9 } }
  max_gradient 2
  translate <-1.2, -0.1, -2.6>
  pigment { rgb <0.9, 0.8, 0.3> } }
difference {
  box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6> }
  isosurface { function { f_sphere(x, y, z, 0.75) } contained_by { box { -1, 1 } } all_intersections }
  rotate <30, 40, 0> translate <1.3, -0.3, -2.6>
  pigment { rgb <0.8, 0.4, 0.9> } }
