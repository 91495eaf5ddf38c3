// expect: tests/bad_input/eval_t_object_for_float.pov:5:13: error: expected a float, found an object
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Ball = sphere { 0, 1 }
sphere { 0, Ball }
