// expect: tests/bad_input/parse_isosurface_no_function.pov:5:14: error: expected argument 1 of 'isosurface' (a function)
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -5 look_at 0 }
isosurface { contained_by { box { -1, 1 } } }
