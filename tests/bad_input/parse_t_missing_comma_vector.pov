// expect: tests/bad_input/parse_t_missing_comma_vector.pov:6:14: error: expected an expression, found ','
// (POV-Ray takes <1, 2 3> without the comma and <1, 2, > with one before the '>' (float4.pov);
// two commas in a row are an error.)
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { <1, , 2>, 1 }
