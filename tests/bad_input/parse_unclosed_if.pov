// expect: tests/bad_input/parse_unclosed_if.pov:5:1: error: expected '#end' to close '#if' at 3:1, found end of file
#version 3.7;
#if (1)
  sphere { 0, 1 }
