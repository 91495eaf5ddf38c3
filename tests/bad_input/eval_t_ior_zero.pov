// expect: tests/bad_input/eval_t_ior_zero.pov:4:49: error: ior must be positive
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { rgbf 1 } interior { ior 0 } }
