// expect: tests/bad_input/parse_unclosed_comment.pov:3:1: error: no '*/' closing this comment
#version 3.7;
/* a comment /* nested */ that never ends
sphere { 0, 1 }
