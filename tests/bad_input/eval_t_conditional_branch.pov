// expect: tests/bad_input/eval_t_conditional_branch.pov:5:9: error: 'ior' is not allowed inside 'finish'
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 finish {
#if (1) ior 1.5 #end
} }
