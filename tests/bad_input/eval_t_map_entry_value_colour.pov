// expect: tests/bad_input/eval_t_map_entry_value_colour.pov:4:49: error: the value of a 'color_map' entry must be a float, found a colour
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { gradient x color_map { [rgb 1 0.5] } } }
