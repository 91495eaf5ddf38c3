// expect: tests/bad_input/parse_t_unterminated_comment.pov:4:17: error: no '*/' closing this comment
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 } /* a comment
that never ends
