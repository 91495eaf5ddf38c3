// expect: tests/bad_input/parse_stray_character.pov:3:17: error: unexpected character '@'
#version 3.7;
sphere { 0, 1 } @
