// expect: tests/bad_input/eval_julia_precision_zero.pov:5:1: error: julia_fractal: precision must be positive, got 0
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 }
julia_fractal { <-0.083, 0, -0.83, -0.025> precision 0 pigment { rgb 1 } }
