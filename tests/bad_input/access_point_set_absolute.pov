// A point-set data file by absolute path outside the readable folders: located at the string.
// expect: tests/bad_input/access_point_set_absolute.pov:5:13: error: point_set: cannot read file "/etc/passwd": it is outside the folders this scene may read (its own folder, the include folders and the working directory; --allow-read DIR adds one)
#version 3.7;
global_settings { assumed_gamma 1.0 }
point_set { "/etc/passwd" }
