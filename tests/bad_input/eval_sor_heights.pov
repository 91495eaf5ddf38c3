// A sor whose heights go down.
// expect: tests/bad_input/eval_sor_heights.pov:5:1: error: sor: point 4: the heights must increase
#version 3.7;
global_settings { assumed_gamma 1.0 }
sor { 5, <1,0>, <1,1>, <1,2>, <1,1.5>, <1,3> }
