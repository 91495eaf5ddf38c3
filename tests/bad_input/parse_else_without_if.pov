// expect: tests/bad_input/parse_else_without_if.pov:4:1: error: '#else' without a matching '#if' or '#while'
#version 3.7;
sphere { 0, 1 }
#else
#end
