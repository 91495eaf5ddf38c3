// A prism declaring more points than it gives.
// expect: tests/bad_input/eval_prism_count_mismatch.pov:5:1: error: prism: 5 points declared, 3 given
#version 3.7;
global_settings { assumed_gamma 1.0 }
prism { 0, 1, 5, <0,0>, <1,0>, <1,1> }
