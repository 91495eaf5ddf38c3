// A prism with -3 points.
// expect: tests/bad_input/eval_prism_negative_count.pov:5:1: error: prism: the number of points must be in [0, 16777216], got -3
#version 3.7;
global_settings { assumed_gamma 1.0 }
prism { 0, 1, -3, <0,0>, <1,0>, <1,1> }
