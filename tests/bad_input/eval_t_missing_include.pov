// expect: tests/bad_input/eval_t_missing_include.pov:4:10: error: cannot find include file "t_no_such_file.inc"
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "t_no_such_file.inc"
sphere { 0, 1 }
