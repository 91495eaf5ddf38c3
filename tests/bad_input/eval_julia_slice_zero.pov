// expect: tests/bad_input/eval_julia_slice_zero.pov:5:1: error: julia_fractal: the slice normal must not be zero nor have a zero fourth component, and its distance must be finite
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 }
julia_fractal { <-0.083, 0, -0.83, -0.025> slice <0, 0, 0, 0>, 0 pigment { rgb 1 } }
