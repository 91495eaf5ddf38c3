// expect: tests/bad_input/eval_t_pattern_keyword_other.pov:4:30: error: 'mortar' is not a keyword of the pattern 'bozo'
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { bozo mortar 0.2 } }
