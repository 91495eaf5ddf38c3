// expect: tests/bad_input/limit_function_image_size.pov:4:45: error: a function image's resolution must be from 2 x 2 to 32768 a side and 33554432 pixels
#version 3.7;
global_settings { assumed_gamma 1 }
plane { z, 0 pigment { image_map { function 1e6, 1e6 { x } } } }
