// expect: tests/bad_input/parse_reserved_weight.pov:3:10: error: 'weight' is a reserved word and cannot be declared
#version 3.7;
#declare weight = 2;
