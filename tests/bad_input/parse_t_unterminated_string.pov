// expect: tests/bad_input/parse_t_unterminated_string.pov:4:10: error: no end quote for this string
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc
sphere { 0, 1 }
