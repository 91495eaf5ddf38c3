// expect: tests/bad_input/eval_function_self_call.pov:4:25: error: unknown function 'F' (a function can call only functions declared before it)
#version 3.7;
global_settings { assumed_gamma 1 }
#declare F = function { F(x, y, z) + 1 }
