// expect: tests/bad_input/eval_area_light_size.pov:4:42: error: area_light sizes must be finite numbers from 1 to 256, found 1e+06
#version 3.7;
global_settings { assumed_gamma 1 }
light_source { 0, rgb 1 area_light x, z, 1e6, 1e6 }
