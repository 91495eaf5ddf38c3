// expect: tests/bad_input/eval_function_internal_missing.pov:5:36: error: f_pattern (internal(77)) is not implemented in pssray
#version 3.7;
global_settings { assumed_gamma 1 }
#declare P = function { internal(77) }
sphere { 0, 1 pigment { function { P(x, y, z) } } }
