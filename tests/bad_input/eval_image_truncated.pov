// A PNG cut in the middle of its data.
// expect: tests/bad_input/eval_image_truncated.pov:5:40: error: cannot read image file "data/image_truncated.png": the image data is damaged (outofdata)
#version 3.7;
global_settings { assumed_gamma 1.0 }
plane { z, 0 pigment { image_map { png "data/image_truncated.png" } } }
