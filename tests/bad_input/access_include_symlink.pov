// A symbolic link in the scene's own folder that points out of it (to /etc/passwd).
// expect: tests/bad_input/access_include_symlink.pov:5:10: error: cannot read include file "data/access_link_out.inc": it is outside the folders this scene may read (its own folder, the include folders and the working directory; --allow-read DIR adds one)
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "data/access_link_out.inc"
