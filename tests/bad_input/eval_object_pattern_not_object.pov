// expect: tests/bad_input/eval_object_pattern_not_object.pov:6:33: error: the object pattern needs an object identifier, found a colour
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 5, -5> look_at 0 }
#declare NotAnObject = rgb 1;
plane { y, 0 pigment { object { NotAnObject rgb 0, rgb 1 } } }
