// expect: tests/bad_input/parse_t_declare_without_name.pov:4:10: error: expected an identifier after '#declare', found '='
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare = 1;
