// expect: tests/bad_input/eval_t_slope_map_float.pov:4:45: error: a 'slope_map' entry needs a <height, slope> vector, found a float
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 normal { bumps slope_map { [0 1] } } }
