// expect: tests/bad_input/eval_t_area_light_zero_size.pov:4:42: error: area_light sizes must be finite numbers from 1 to 256, found 0
#version 3.7;
global_settings { assumed_gamma 1.0 }
light_source { 0, rgb 1 area_light x, y, 0, 4 }
