// expect: tests/bad_input/eval_t_texture_pattern_no_map.pov:4:15: error: a pattern in a texture needs a texture_map
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 texture { bozo } }
