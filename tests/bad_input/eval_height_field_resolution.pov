// expect: tests/bad_input/eval_height_field_resolution.pov:5:25: error: height_field: the function's resolution must be from 2 x 2 to 32768 a side and 16777216 points
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -5 look_at 0 }
height_field { function 1e12, 1e12 { x } }
