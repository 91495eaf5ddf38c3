// expect: tests/bad_input/eval_blob_component_modifier.pov:5:34: error: 'no_shadow' is not allowed in a blob's sphere
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -5 look_at 0 }
blob { sphere { 0, 1, strength 1 no_shadow } }
