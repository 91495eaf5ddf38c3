// expect: tests/bad_input/parse_t_stray_character.pov:4:17: error: unexpected character '$'
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 } $
