// An image outside the folders the scene may read.
// expect: tests/bad_input/access_image_outside.pov:5:40: error: cannot read image file "/etc/passwd": it is outside the folders this scene may read (its own folder, the include folders and the working directory; --allow-read DIR adds one)
#version 3.7;
global_settings { assumed_gamma 1.0 }
plane { z, 0 pigment { image_map { png "/etc/passwd" } } }
