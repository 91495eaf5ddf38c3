// expect: tests/bad_input/parse_t_unknown_keyword.pov:4:1: error: expected a statement, found 'spheer'
#version 3.7;
global_settings { assumed_gamma 1.0 }
spheer { 0, 1 }
