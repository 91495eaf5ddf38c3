// expect: tests/bad_input/eval_array_uninitialized.pov:5:28: error: array element used before it was given a value (uninitialized array element)
#version 3.7;
#declare A = array[3];
#declare A[0] = 1;
sphere { 0, A[0] translate A[1] }
