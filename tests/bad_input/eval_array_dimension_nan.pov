// expect: tests/bad_input/eval_array_dimension_nan.pov:3:20: error: an array dimension must be a number from 1 to 4000000, found nan
#version 3.7;
#declare A = array[sqrt(-1)];
