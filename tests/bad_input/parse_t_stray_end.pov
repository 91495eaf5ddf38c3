// expect: tests/bad_input/parse_t_stray_end.pov:5:1: error: '#end' without a matching '#if' or '#while'
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 }
#end
