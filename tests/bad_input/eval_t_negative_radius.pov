// expect: tests/bad_input/eval_t_negative_radius.pov:4:1: error: sphere: radius must be positive, got -1
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, -1 }
