// expect: tests/bad_input/eval_parametric_accuracy_zero.pov:5:1: error: parametric: accuracy must be positive, got 0
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 }
parametric { function { u } function { v } function { 0 } <0, 0>, <1, 1> accuracy 0 pigment { rgb 1 } }
