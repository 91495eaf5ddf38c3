// expect: tests/bad_input/eval_t_singular_matrix.pov:4:22: error: 'matrix': singular matrix
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 matrix <0, 0, 0,  0, 0, 0,  0, 0, 0,  0, 0, 0> }
