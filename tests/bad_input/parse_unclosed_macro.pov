// expect: tests/bad_input/parse_unclosed_macro.pov:3:1: error: '#macro Ball' has no matching '#end'
#version 3.7;
#macro Ball(R)
  sphere { 0, R }
