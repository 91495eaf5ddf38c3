// expect: tests/bad_input/eval_blob_radius.pov:5:1: error: blob: component 2: radius must be positive, got -1
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -5 look_at 0 }
blob { threshold 0.5 sphere { 0, 1, 1 } sphere { x, -1, 1 } }
