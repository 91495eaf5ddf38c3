// expect: tests/bad_input/parse_t_missing_end.pov:6:1: error: expected '#end' to close '#if' at 4:1, found end of file
#version 3.7;
global_settings { assumed_gamma 1.0 }
#if (1)
  sphere { 0, 1 }
