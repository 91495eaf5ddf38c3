// jitter: each area-light sample moved anywhere within its grid cell for every shadow test
// (POV-Ray draws random offsets, pssray hashes them), on a 5x5 full grid, a 4x4 adaptive 1 and
// a circular 6x6. The penumbrae match POV-Ray only in their statistics (profile and noise);
// pixels differ there by the noise, and are identical everywhere the light is wholly seen or
// wholly hidden.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 6, -5> look_at <0, 0, 0.3> }
light_source { <-2, 4, -1> rgb 0.4 area_light <2, 0, 0>, <0, 0, 2>, 5, 5 jitter }
light_source { <2, 4, -1> rgb 0.4 area_light <2, 0, 0>, <0, 0, 2>, 4, 4 adaptive 1 jitter }
light_source { <0, 5, 2> rgb 0.3 area_light <2.5, 0, 0>, <0, 0, 2.5>, 6, 6 jitter circular }
plane { y, 0 pigment { rgb 1 } }
cylinder { <0, 0, 0>, <0, 1.5, 0>, 0.06 pigment { rgb <1, 0.2, 0.2> } }
sphere { <-1.2, 0.5, 1>, 0.5 pigment { rgb <0.2, 0.4, 1> } }
box { <0.8, 0, 0.8>, <1.6, 0.8, 1.6> pigment { rgb <0.9, 1, 0.6> } }
