// expect: tests/bad_input/eval_patch_flatness_nan.pov:3:1: error: bicubic_patch: flatness must be finite, got nan
#version 3.7;
bicubic_patch { type 1 flatness sqrt(-1) u_steps 3 <0,0,2>, <1,0,0>, <2,0,0>, <3,0,-2>, <0,1,0>, <1,1,0>, <2,1,0>, <3,1,0>,
  <0,2,0>, <1,2,0>, <2,2,0>, <3,2,0>, <0,3,2>, <1,3,0>, <2,3,0>, <3,3,-2> }
