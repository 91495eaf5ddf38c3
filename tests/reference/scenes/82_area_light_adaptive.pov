// adaptive area lights: 5x5 adaptive 0, 4x4 adaptive 1 and 9x9 adaptive 1. A part of the
// grid whose corners agree (within 0.1 summed over r, g, b) is their mean; the filtering
// box's shadow tests that threshold.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 6, -5> look_at <0, 0, 0.3> }
light_source { <-2, 4, -1> rgb 0.4 area_light <2, 0, 0>, <0, 0, 2>, 5, 5 adaptive 0 }
light_source { <2, 4, -1> rgb 0.4 area_light <2, 0, 0>, <0, 0, 2>, 4, 4 adaptive 1 }
light_source { <0, 5, 2> rgb 0.3 area_light <2.5, 0, 0>, <0, 0, 2.5>, 9, 9 adaptive 1 }
plane { y, 0 pigment { rgb 1 } }
cylinder { <0, 0, 0>, <0, 1.5, 0>, 0.06 pigment { rgb <1, 0.2, 0.2> } }
sphere { <-1.2, 0.5, 1>, 0.5 pigment { rgb <0.2, 0.4, 1> } }
box { <0.8, 0, 0.8>, <1.6, 0.8, 1.6> pigment { rgbf <0.9, 1, 0.6, 0.97> } }
