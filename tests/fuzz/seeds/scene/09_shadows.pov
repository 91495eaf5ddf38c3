// Shadows: two coloured point lights (two shadows), a shadowless fill light, a faded light
// (fade_distance / fade_power), a no_shadow object, a transparent (filtering) shadow caster.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 5, -7> look_at <0, 0.3, 0> }
light_source { <-5, 6, -3>, rgb <1, 0.6, 0.6> }
light_source { <4, 7, -2>, rgb <0.5, 0.6, 1> }
light_source { <0, 3, -8>, rgb 0.25 shadowless }
light_source { <2.5, 1.2, 2.5>, rgb <1, 1, 0.6> fade_distance 1.5 fade_power 2 }
background { rgb 0.1 }

plane { y, 0 pigment { rgb 0.8 } }
sphere { <-1.5, 0.8, 0>, 0.7 pigment { rgb <1, 1, 1> } }
box { <0.6, 0, -0.5>, <1.5, 1.6, 0.4> pigment { rgb <0.9, 0.8, 0.2> } }
// the green sphere casts no shadow
sphere { <0, 0.5, -1.8>, 0.45 pigment { rgb <0.2, 0.9, 0.3> } no_shadow }
// a filtering sphere: its shadow is tinted
sphere { <1.2, 0.8, 1.8>, 0.6 pigment { rgbf <1, 0.3, 0.1, 0.8> } }
// a transmitting disc standing up: grey-lighter shadow
disc { <-1.3, 1, 2>, <0.3, 0, -1>, 0.8 pigment { rgbt <0.2, 0.2, 1, 0.5> } }
