// expect: tests/bad_input/eval_patch_negative_steps.pov:3:1: error: bicubic_patch: v_steps must be from 0 to 10, got -3
#version 3.7;
bicubic_patch { type 0 v_steps -3 <0,0,2>, <1,0,0>, <2,0,0>, <3,0,-2>, <0,1,0>, <1,1,0>, <2,1,0>, <3,1,0>,
  <0,2,0>, <1,2,0>, <2,2,0>, <3,2,0>, <0,3,2>, <1,3,0>, <2,3,0>, <3,3,-2> }
