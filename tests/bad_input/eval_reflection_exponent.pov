// expect: tests/bad_input/eval_reflection_exponent.pov:6:68: error: reflection exponent must be positive
// A reflection exponent of 0 would raise the reflected colour to 1/0.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at 0 }
sphere { 0, 1 pigment { rgb 1 } finish { reflection { 0.5 exponent 0 } } }
