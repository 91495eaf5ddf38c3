// expect: tests/bad_input/parse_t_box_missing_corner.pov:4:9: error: expected argument 2 of 'box' (a vector), found '}'
#version 3.7;
global_settings { assumed_gamma 1.0 }
box { 0 }
