// expect: tests/bad_input/eval_function_internal_missing.pov:5:36: error: f_dupin_cyclid (internal(16)) is not implemented in pssray
#version 3.7;
global_settings { assumed_gamma 1 }
#include "functions.inc"
sphere { 0, 1 pigment { function { f_dupin_cyclid(x, y, z, 1, 2, 1, 0, 0, 1) } } }
