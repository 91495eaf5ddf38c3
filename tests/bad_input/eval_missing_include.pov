// expect: tests/bad_input/eval_missing_include.pov:3:10: error: cannot find include file "no_such_file.inc"
#version 3.7;
#include "no_such_file.inc"
