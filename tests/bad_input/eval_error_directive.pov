// expect: tests/bad_input/eval_error_directive.pov:3:1: error: #error: stopped by the scene
#version 3.7;
#error concat("stopped by ", "the scene")
