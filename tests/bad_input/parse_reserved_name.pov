// expect: tests/bad_input/parse_reserved_name.pov:3:10: error: 'feature_size' is a reserved word and cannot be declared
#version 3.7;
#declare feature_size = 2;
