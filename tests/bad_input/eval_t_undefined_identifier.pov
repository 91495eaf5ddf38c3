// expect: tests/bad_input/eval_t_undefined_identifier.pov:4:13: error: unknown identifier 'Radius'
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, Radius }
