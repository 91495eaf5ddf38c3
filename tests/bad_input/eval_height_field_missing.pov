// expect: tests/bad_input/eval_height_field_missing.pov:5:20: error:
// expect: no_such_heights.png
#version 3.7;
global_settings { assumed_gamma 1 }
height_field { png "no_such_heights.png" }
