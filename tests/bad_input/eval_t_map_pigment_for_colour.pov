// expect: tests/bad_input/eval_t_map_pigment_for_colour.pov:4:51: error: 'pigment { }' is not allowed in a 'color_map' entry (a colour is required; pigments go in a pigment_map)
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { gradient x color_map { [0 pigment { rgb 1 }] [1 rgb 0] } } }
