// expect: tests/bad_input/eval_t_string_for_float.pov:4:13: error: expected a float, found a string
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, "one" }
