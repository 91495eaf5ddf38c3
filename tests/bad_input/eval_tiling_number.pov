// expect: tests/bad_input/eval_tiling_number.pov:5:24: error: tiling: tiling number must be between 1 and 27
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 5, -5> look_at 0 }
plane { y, 0 pigment { tiling 28 } }
