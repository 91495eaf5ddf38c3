// expect: tests/bad_input/parse_t_unclosed_brace.pov:5:1: error: expected '}' to close 'sphere' at 4:1, found end of file
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { rgb 1 }
