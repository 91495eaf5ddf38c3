// expect: tests/bad_input/eval_isosurface_nan.pov:5:1: error: isosurface: max_gradient must be positive, got
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -5 look_at 0 }
isosurface { function { x } max_gradient sqrt(-1) }
