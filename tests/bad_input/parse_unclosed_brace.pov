// expect: tests/bad_input/parse_unclosed_brace.pov:5:1: error: expected '}' to close 'sphere' at 3:1, found end of file
#version 3.7;
sphere { 0, 1
  pigment { rgb 1 }
