// Perspective camera with explicit right/up (a 4:3 view of 1.6 by 1.2), angle, a tilted
// sky vector and an off-axis look_at; a left-right asymmetric scene shows any mirroring.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <-1, 3, -6>
  right x * 1.6
  up y * 1.2
  sky <0.25, 1, 0>
  angle 50
  look_at <0.5, 0.7, 0.5>
}
light_source { <-4, 9, -7>, rgb 1 }
background { rgb <0.35, 0.5, 0.75> }

plane { y, 0 pigment { checker rgb <0.9, 0.9, 0.85> rgb <0.3, 0.3, 0.3> } }
sphere { <-1.5, 0.7, 0>, 0.7 pigment { rgb <1, 0.2, 0.2> } }
box { <0.3, 0, -0.5>, <1.3, 2, 0.5> pigment { rgb <0.2, 0.8, 0.3> } }
cone { <2.5, 0, 1>, 0.6, <2.5, 1.5, 1>, 0 pigment { rgb <0.3, 0.4, 1> } }
