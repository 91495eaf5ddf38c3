// expect: tests/bad_input/parse_t_missing_comma_vector.pov:5:17: error: expected an expression, found '>'
// (POV-Ray takes <1, 2 3> without the comma; a comma with nothing after it is an error.)
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { <1, 2, >, 1 }
