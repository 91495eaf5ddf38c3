// Ground fog without fog_alt would divide by zero at every pixel (POV-Ray renders garbage).
// expect: tests/bad_input/eval_fog_ground_alt_zero.pov:5:1: error: ground fog (fog_type 2) needs a fog_alt other than 0
#version 3.7;
global_settings { assumed_gamma 1.0 }
fog { fog_type 2 distance 3 rgb 0.5 }
sphere { 0, 1 pigment { rgb 1 } }
