// expect: tests/bad_input/eval_isosurface_accuracy.pov:5:1: error: isosurface: accuracy must be positive, got 0
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -5 look_at 0 }
isosurface { function { x * x + y * y + z * z - 1 } accuracy 0 }
