// expect: tests/bad_input/eval_patch_no_type.pov:3:1: error: bicubic_patch: needs its type: 'type 0' or 'type 1'
#version 3.7;
bicubic_patch { flatness 0.1 <0,0,2>, <1,0,0>, <2,0,0>, <3,0,-2>, <0,1,0>, <1,1,0>, <2,1,0>, <3,1,0>,
  <0,2,0>, <1,2,0>, <2,2,0>, <3,2,0>, <0,3,2>, <1,3,0>, <2,3,0>, <3,3,-2> }
