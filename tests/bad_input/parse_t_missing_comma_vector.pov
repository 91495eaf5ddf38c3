// expect: tests/bad_input/parse_t_missing_comma_vector.pov:4:16: error: expected '>' to close '<' at 4:10, found '3'
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { <1, 2 3>, 1 }
