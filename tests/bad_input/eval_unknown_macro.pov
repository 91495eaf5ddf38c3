// expect: tests/bad_input/eval_unknown_macro.pov:3:1: error: unknown macro 'Ball'
#version 3.7;
Ball(1)
