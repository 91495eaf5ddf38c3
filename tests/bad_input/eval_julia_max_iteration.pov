// expect: tests/bad_input/eval_julia_max_iteration.pov:5:1: error: julia_fractal: max_iteration must be from 1 to 100000, got 1e+12
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 }
julia_fractal { <-0.083, 0, -0.83, -0.025> max_iteration 1e12 pigment { rgb 1 } }
