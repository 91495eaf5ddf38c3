// Area light: a 5x5 grid (no jitter, full grid) gives soft shadows; a point light adds a
// second, hard shadow. Rendered at 320x240 to resolve the penumbra.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 4, -6> look_at <0, 0.5, 0> }
light_source { <-2, 6, -2>, rgb 0.9
  area_light <3, 0, 0>, <0, 0, 3>, 5, 5 }
light_source { <5, 5, -5>, rgb 0.2 }
background { rgb <0.15, 0.15, 0.2> }

plane { y, 0 pigment { rgb <0.85, 0.85, 0.8> } }
sphere { <-0.8, 1, 0.3>, 0.8 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
box { <0.6, 0, -0.3>, <1.6, 2.2, 0.7> rotate y*20 pigment { rgb <0.3, 0.6, 0.9> } }
cylinder { <-1.8, 0, -1.5>, <-1.8, 0.6, -1.5>, 0.3 pigment { rgb <0.4, 0.9, 0.4> } }
