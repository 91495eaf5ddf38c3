// A PPM whose header claims 40000 x 40000 pixels (64 bytes of data).
// expect: tests/bad_input/limit_image_huge_ppm.pov:5:40: error: cannot read image file "data/image_huge.ppm": the image is 40000x40000 pixels; at most 32768 a side and 33554432 pixels are read
#version 3.7;
global_settings { assumed_gamma 1.0 }
plane { z, 0 pigment { image_map { ppm "data/image_huge.ppm" } } }
