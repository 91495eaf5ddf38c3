// POV-Ray's include folder is searched by default; --no-default-include turns that off.
// args: --no-default-include
// expect: tests/bad_input/access_no_default_include.pov:6:10: error: cannot find include file "colors.inc"
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
sphere { 0, 1 pigment { Red } }
