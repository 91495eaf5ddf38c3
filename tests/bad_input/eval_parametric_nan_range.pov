// expect: tests/bad_input/eval_parametric_nan_range.pov:6:1: error: parametric: the (u, v) range must be finite
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 }
#declare N = sqrt(-1);
parametric { function { u } function { v } function { 0 } <0, 0>, <N, 1> pigment { rgb 1 } }
