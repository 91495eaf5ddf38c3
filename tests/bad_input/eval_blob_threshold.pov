// expect: tests/bad_input/eval_blob_threshold.pov:5:1: error: blob: threshold must be positive, got -0.5
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -5 look_at 0 }
blob { threshold -0.5 sphere { 0, 1, 1 } }
