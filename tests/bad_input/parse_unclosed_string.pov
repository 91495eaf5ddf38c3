// expect: tests/bad_input/parse_unclosed_string.pov:3:17: error: no end quote for this string
#version 3.7;
#declare Name = "no end quote;
sphere { 0, 1 }
