// expect: tests/bad_input/eval_object_pattern_entries.pov:5:63: error: the object pattern takes two entries (outside, inside)
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 5, -5> look_at 0 }
plane { y, 0 pigment { object { sphere { 0, 1 } rgb 0, rgb 1, rgb 0.5 } } }
