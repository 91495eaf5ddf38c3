// expect: tests/bad_input/limit_patch_steps.pov:3:1: error: bicubic_patch: u_steps must be from 0 to 10, got 1e+09
#version 3.7;
bicubic_patch { type 1 u_steps 1e9 v_steps 1e9 <0,0,2>, <1,0,0>, <2,0,0>, <3,0,-2>, <0,1,0>, <1,1,0>, <2,1,0>, <3,1,0>,
  <0,2,0>, <1,2,0>, <2,2,0>, <3,2,0>, <0,3,2>, <1,3,0>, <2,3,0>, <3,3,-2> }
