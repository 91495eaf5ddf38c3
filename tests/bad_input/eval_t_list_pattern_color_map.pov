// expect: tests/bad_input/eval_t_list_pattern_color_map.pov:4:33: error: 'color_map' cannot be used with the list pattern 'checker' (its entries follow the pattern keyword)
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { checker color_map { [0 rgb 1] [1 rgb 0] } } }
