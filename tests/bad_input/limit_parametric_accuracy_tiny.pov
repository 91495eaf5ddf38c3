// expect: tests/bad_input/limit_parametric_accuracy_tiny.pov:5:1: error: parametric: accuracy 1e-12 is too fine for the (u, v) range
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 }
parametric { function { u } function { v } function { 0 } <0, 0>, <1000, 1000> accuracy 1e-12 pigment { rgb 1 } }
