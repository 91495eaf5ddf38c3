// A text object whose font file is not a font.
// expect: tests/bad_input/eval_text_not_a_font.pov:5:1: error: text: cannot read the font file 'tests/bad_input/data/not_a_font.ttf'
#version 3.7;
global_settings { assumed_gamma 1.0 }
text { ttf "data/not_a_font.ttf" "A" 1, 0 }
