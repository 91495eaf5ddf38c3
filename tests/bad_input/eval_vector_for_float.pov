// expect: tests/bad_input/eval_vector_for_float.pov:3:13: error: expected a float, found a vector
#version 3.7;
sphere { 0, <1, 2, 3> }
