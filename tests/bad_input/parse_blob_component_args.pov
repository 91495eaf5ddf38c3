// expect: tests/bad_input/parse_blob_component_args.pov:5:43: error: expected the strength of a blob's cylinder, found '}'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -5 look_at 0 }
blob { cylinder { <0, 0, 0>, <1, 0, 0>, 1 } }
