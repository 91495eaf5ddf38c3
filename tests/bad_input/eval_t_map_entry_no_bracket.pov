// expect: tests/bad_input/eval_t_map_entry_no_bracket.pov:4:48: error: expected '[' to begin a 'color_map' entry, found a float
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { gradient x color_map { 0 rgb 1 } } }
