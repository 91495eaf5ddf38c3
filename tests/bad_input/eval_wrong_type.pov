// expect: tests/bad_input/eval_wrong_type.pov:4:10: error: expected a vector, found a pigment
#version 3.7;
#declare P = pigment { rgb 1 }
sphere { P, 1 }
