// A binary PLY file included as a scene: refused as a whole, no bytes of it echoed.
// expect: tests/bad_input/access_include_binary.pov:5:10: error: include file "tests/bad_input/data/access_binary.ply" is not a scene file (it contains NUL bytes)
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "data/access_binary.ply"
