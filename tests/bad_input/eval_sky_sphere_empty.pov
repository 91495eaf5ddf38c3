// A sky_sphere with no pigment (POV-Ray: "Empty sky_sphere statement").
// expect: tests/bad_input/eval_sky_sphere_empty.pov:5:1: error: sky_sphere needs at least one pigment
#version 3.7;
global_settings { assumed_gamma 1.0 }
sky_sphere { rotate y * 30 }
sphere { 0, 1 pigment { rgb 1 } }
