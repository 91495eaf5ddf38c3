// expect: tests/bad_input/eval_t_average_no_map.pov:4:25: error: 'average' needs a pigment_map (the pigments and their weights)
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { average } }
