// An absolute path outside the scene's folder, the include folders and the working directory.
// expect: tests/bad_input/access_include_absolute.pov:5:10: error: cannot read include file "/etc/passwd": it is outside the folders this scene may read (its own folder, the include folders and the working directory; --allow-read DIR adds one)
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "/etc/passwd"
