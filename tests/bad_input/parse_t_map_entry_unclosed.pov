// expect: tests/bad_input/parse_t_map_entry_unclosed.pov:4:57: error: expected ']' to close '[' at 4:48, found '}'
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { gradient x color_map { [0 rgb 1 } } }
