// expect: tests/bad_input/eval_julia_quaternion_sin.pov:5:1: error: julia_fractal: quaternion has only sqr and cube, not sin (use hypercomplex)
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -5> look_at 0 }
julia_fractal { <-0.083, 0, -0.83, -0.025> quaternion sin pigment { rgb 1 } }
