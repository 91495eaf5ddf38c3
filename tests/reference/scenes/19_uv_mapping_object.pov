// uv_mapping as an object modifier: the next texture, pigment or normal the object is given is
// uv-mapped (`uv_mapping pigment { }` = `pigment { uv_mapping }`, measured), on a bicubic_patch
// with uv_vectors as portfolio/allobjects.pov writes it, on a sphere and on a box.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 4, -7> look_at <0, 0.3, 0> }
light_source { <-3, 10, -8> rgb 1 }
plane { y, -1 pigment { rgb 0.6 } }
bicubic_patch { type 1 flatness 0.001 u_steps 4 v_steps 4
  uv_vectors <0, 0> <1, 0> <1, 1> <0, 1>
  <0, 0, 0>, <1, 0, 1>, <2, 0, 1>, <3, 0, 0>,
  <0, 1, 1>, <1, 1, 2>, <2, 1, 2>, <3, 1, 1>,
  <0, 2, 1>, <1, 2, 2>, <2, 2, 2>, <3, 2, 1>,
  <0, 3, 0>, <1, 3, 1>, <2, 3, 1>, <3, 3, 0>
  uv_mapping
  texture { pigment { checker rgb <1, 0.3, 0.2> rgb 1 scale 1/3 } finish { phong 0.6 phong_size 20 } }
  translate <-1.5, -1.5, 0> rotate <-70, 0, 0> scale 0.7 translate <-2.2, 0, 0> }
sphere { <0.3, 0.2, 0>, 1 uv_mapping pigment { checker rgb <0.2, 0.4, 1> rgb 1 scale 0.1 } }
box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6> uv_mapping pigment { checker rgb <0.1, 0.7, 0.2> rgb 1 scale 0.25 }
  rotate <30, 40, 0> translate <2.4, 0, 0> }
