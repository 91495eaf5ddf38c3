// expect: tests/bad_input/eval_julia_precision_nan.pov:6:1: error: julia_fractal: precision must be positive, got NaN
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 }
#declare N = sqrt(-1);
julia_fractal { <-0.083, 0, -0.83, -0.025> precision N pigment { rgb 1 } }
