// expect: tests/bad_input/eval_function_unknown_identifier.pov:4:29: error: unknown identifier 'Scale'
#version 3.7;
global_settings { assumed_gamma 1 }
#declare F = function { x * Scale }
sphere { 0, 1 pigment { function { F(x, y, z) } } }
