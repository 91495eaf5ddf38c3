// expect: tests/bad_input/eval_parametric_precompute_deep.pov:5:1: error: parametric: precompute's depth must be from 0 to 20, got 40
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 }
parametric { function { u } function { v } function { 0 } <0, 0>, <1, 1> precompute 40 x, y, z pigment { rgb 1 } }
