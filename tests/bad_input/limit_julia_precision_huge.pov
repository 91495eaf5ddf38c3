// expect: tests/bad_input/limit_julia_precision_huge.pov:5:1: error: julia_fractal: precision 1e+09 with max_iteration 50 would take over 1e+07 iterations per ray
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 }
julia_fractal { <-0.083, 0, -0.83, -0.025> precision 1e9 max_iteration 50 pigment { rgb 1 } }
