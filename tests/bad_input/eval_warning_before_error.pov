// expect: tests/bad_input/eval_warning_before_error.pov:5:15: warning: divide by zero
// expect: tests/bad_input/eval_warning_before_error.pov:6:1: error: sphere: radius must be positive, got inf
#version 3.7;
global_settings { assumed_gamma 1 }
#declare R = 1/0;
sphere { 0, R }
