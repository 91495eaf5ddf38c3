// expect: tests/bad_input/eval_t_pattern_unknown.pov:4:25: error: unknown identifier 'bozzo' (nor is it a pattern)
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { bozzo } }
