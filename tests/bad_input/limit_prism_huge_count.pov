// A prism claiming 1e12 points: refused before anything is allocated.
// expect: tests/bad_input/limit_prism_huge_count.pov:5:1: error: prism: the number of points must be in [0, 16777216], got 1e+12
#version 3.7;
global_settings { assumed_gamma 1.0 }
prism { 0, 1, 1e12, <0,0>, <1,0>, <1,1> }
