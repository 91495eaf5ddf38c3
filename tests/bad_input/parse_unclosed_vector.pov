// expect: tests/bad_input/parse_unclosed_vector.pov:3:22: error: expected '>' to close '<' at 3:10, found '}'
#version 3.7;
sphere { <0, 0, 0, 1 }
