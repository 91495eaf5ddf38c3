// expect: tests/bad_input/eval_height_field_truncated.pov:5:20: error: cannot read image file "data/truncated_heights.png"
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -5 look_at 0 }
height_field { png "data/truncated_heights.png" }
