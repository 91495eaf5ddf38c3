// expect: tests/bad_input/eval_function_argument_count.pov:5:36: error: 'F' takes 2 arguments, found 3
#version 3.7;
global_settings { assumed_gamma 1 }
#declare F = function(a, b) { a * b }
sphere { 0, 1 pigment { function { F(x, y, z) } } }
