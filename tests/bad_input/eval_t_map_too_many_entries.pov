// expect: tests/bad_input/eval_t_map_too_many_entries.pov:4:65: error: 'color_map' has more than 256 entries
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { gradient x color_map { #for (i, 0, 256) [i / 256 rgb 1] #end } } }
