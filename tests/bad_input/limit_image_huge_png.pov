// A PNG whose header claims 100000 x 100000 pixels.
// expect: tests/bad_input/limit_image_huge_png.pov:5:40: error: cannot read image file "data/image_huge.png": the image is 100000x100000 pixels; at most 32768 a side and 33554432 pixels are read
#version 3.7;
global_settings { assumed_gamma 1.0 }
plane { z, 0 pigment { image_map { png "data/image_huge.png" } } }
