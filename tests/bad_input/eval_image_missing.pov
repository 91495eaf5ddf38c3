// A missing image file, reported at its name.
// expect: tests/bad_input/eval_image_missing.pov:5:40: error: cannot find image file "data/no_such_image.png"
#version 3.7;
global_settings { assumed_gamma 1.0 }
plane { z, 0 pigment { image_map { png "data/no_such_image.png" } } }
