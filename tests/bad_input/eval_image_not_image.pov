// A file named .png that holds text.
// expect: tests/bad_input/eval_image_not_image.pov:5:40: error: cannot read image file "data/image_not_image.png": not a readable image (unknown image type)
#version 3.7;
global_settings { assumed_gamma 1.0 }
plane { z, 0 pigment { image_map { png "data/image_not_image.png" } } }
