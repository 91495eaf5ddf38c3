// bicubic_patch: POV-Ray's documented patch as type 1 with flatness (adaptive pieces) and as
// type 0 without (a full 2^3 x 2^4 grid), a uv_mapped checker with uv_vectors, a patch cut by
// a sphere in CSG (it is not a solid: only the sphere's inside keeps it), and flat boxes:
// a screen.inc-style rectangle and one intersected with a sphere (the cross-section shows).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -10> look_at <0, 0.5, 0> angle 55 }
light_source { <5, 12, -8>, rgb 1 }
background { rgb <0.4, 0.5, 0.7> }
plane { y, -1.5 pigment { checker rgb 1, rgb 0.4 } }
bicubic_patch { type 1 flatness 0.05 u_steps 4 v_steps 4,
  <0, 0, 2>, <1, 0, 0>, <2, 0, 0>, <3, 0, -2>,
  <0, 1, 0>, <1, 1, 0>, <2, 1, 0>, <3, 1, 0>,
  <0, 2, 0>, <1, 2, 0>, <2, 2, 0>, <3, 2, 0>,
  <0, 3, 2>, <1, 3, 0>, <2, 3, 0>, <3, 3, -2>
  pigment { checker rgb <1, 0.2, 0.2>, rgb 1 } finish { phong 0.6 }
  translate <-1.5, -1.5, 0> rotate <70, -30, 0> scale 0.8 translate <-3, 0.3, 1> }
bicubic_patch { type 0 u_steps 3 v_steps 4
  <0, 0, 2>, <1, 0, 0>, <2, 0, 0>, <3, 0, -2>,
  <0, 1, 0>, <1, 1, 0>, <2, 1, 0>, <3, 1, 0>,
  <0, 2, 0>, <1, 2, 0>, <2, 2, 0>, <3, 2, 0>,
  <0, 3, 2>, <1, 3, 0>, <2, 3, 0>, <3, 3, -2>
  pigment { rgb <0.3, 0.9, 0.4> } finish { specular 0.6 }
  translate <-1.5, -1.5, 0> rotate <40, 20, 0> scale 0.7 translate <0, 0.6, 2.5> }
bicubic_patch { type 1 u_steps 3 v_steps 3 uv_vectors <0, 0>, <2, 0>, <2, 1>, <0, 1>
  <0, 0, 0>, <1, 0, 1>, <2, 0, 1>, <3, 0, 0>,
  <0, 1, 1>, <1, 1, 2>, <2, 1, 2>, <3, 1, 1>,
  <0, 2, 1>, <1, 2, 2>, <2, 2, 2>, <3, 2, 1>,
  <0, 3, 0>, <1, 3, 1>, <2, 3, 1>, <3, 3, 0>
  pigment { uv_mapping checker rgb <0.2, 0.3, 1>, rgb 1 scale 0.25 }
  translate <-1.5, -1.5, 0> rotate <-60, 0, 0> scale 0.7 translate <3, 0, 1.5> }
intersection {
  bicubic_patch { type 1 u_steps 3 v_steps 3 
  <0, 0, 2>, <1, 0, 0>, <2, 0, 0>, <3, 0, -2>,
  <0, 1, 0>, <1, 1, 0>, <2, 1, 0>, <3, 1, 0>,
  <0, 2, 0>, <1, 2, 0>, <2, 2, 0>, <3, 2, 0>,
  <0, 3, 2>, <1, 3, 0>, <2, 3, 0>, <3, 3, -2>
  translate <-1.5, -1.5, 0> }
  sphere { <0.5, 0, 0>, 1.3 }
  pigment { rgb <1, 0.8, 0.3> } rotate <60, 0, 0> scale 0.8 translate <-2, 0, -2.5> }
box { <-1e-6, -1e-6, 0>, <1, 1, 0> pigment { rgb <0.9, 0.5, 0.9> } scale 1.6 rotate <0, -20, 0> translate <0.2, -1, -2.5> }
intersection {
  box { <-2, -2, 0>, <2, 2, 0> }
  sphere { 0, 1 }
  pigment { rgb <0.3, 0.9, 0.9> } rotate <-50, 30, 0> translate <2.6, 0, -2.6> }
