// expect: tests/bad_input/eval_pavement_sides.pov:5:24: error: pavement: number_of_sides must be 3, 4 or 6
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 5, -5> look_at 0 }
plane { y, 0 pigment { pavement number_of_sides 5 } }
