// expect: tests/bad_input/parse_function_unclosed.pov:5:1: error: expected '}' to close 'function' at 4:23, found end of file
#version 3.7;
global_settings { assumed_gamma 1 }
#declare F = function { x + 1
