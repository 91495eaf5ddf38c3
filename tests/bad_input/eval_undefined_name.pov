// expect: tests/bad_input/eval_undefined_name.pov:3:13: error: unknown identifier 'Radius'
#version 3.7;
sphere { 0, Radius }
