// Orthographic camera: parallel rays along look_at - location with explicit right/up
// sizes, viewing an arrangement of boxes and spheres from an oblique corner.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { orthographic
  location <6, 7, -8>
  look_at <0, 0.5, 0>
  right x * 8
  up y * 6 }
light_source { <-5, 10, -6>, rgb 1 }
background { rgb <0.1, 0.1, 0.1> }

plane { y, 0 pigment { checker rgb <0.8, 0.8, 0.8> rgb <0.4, 0.4, 0.4> } }
box { <-2.5, 0, -1>, <-1, 1.5, 0.5> pigment { rgb <1, 0.3, 0.2> } }
box { <0.5, 0, 0.5>, <2.5, 0.6, 2> pigment { rgb <0.3, 0.8, 0.3> } }
sphere { <0.2, 0.9, -1.5>, 0.9 pigment { rgb <0.3, 0.4, 1> } finish { phong 0.6 } }
cylinder { <2, 0, -2>, <2, 2.2, -2>, 0.4 pigment { rgb <1, 0.9, 0.2> } }
