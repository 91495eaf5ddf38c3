// expect: tests/bad_input/eval_box_line.pov:3:1: error: box: corners <0, 0, 0> and <1, 0, 0> span zero size along two or three axes (a line or a point: nothing to see)
#version 3.7;
box { <0, 0, 0>, <1, 0, 0> }
