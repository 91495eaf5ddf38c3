// ovus: eggs with the bottom sphere bigger, the top one bigger (below twice: still an egg),
// the top one at least twice (POV-Ray's substituted sphere), one cut by a box (difference: the
// cut face shows the ovus's inside), one intersected with an ovus, and one scaled and rotated.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -10> look_at <0, 0.8, 0> angle 55 }
light_source { <5, 12, -8>, rgb 1 }
background { rgb <0.4, 0.5, 0.7> }
plane { y, -1 pigment { checker rgb 1, rgb 0.4 } }
ovus { 1, 0.6 pigment { rgb <1, 0.5, 0.2> } finish { phong 0.6 } translate <-3.5, 0, 1> }
ovus { 0.7, 1.2 pigment { rgb <0.3, 0.9, 0.4> } finish { phong 0.6 } translate <-1, -0.3, 2> }
ovus { 0.3, 0.8 pigment { rgb <0.4, 0.5, 1> } finish { phong 0.6 } translate <1.2, -0.2, 2.5> }
difference {
  ovus { 1, 0.5 }
  box { <-2, -0.2, -2>, <0, 3, 0> }
  pigment { rgb <0.9, 0.8, 0.3> } finish { phong 0.4 } rotate y*-30 translate <3.4, 0, 1.2> }
intersection {
  ovus { 0.9, 0.7 }
  ovus { 0.9, 0.7 rotate z*180 translate y*1.3 }
  pigment { rgb <0.9, 0.4, 0.9> } finish { phong 0.5 } translate <-1.6, 0.1, -2.2> }
ovus { 1, 0.4 scale <1, 1.3, 0.8> rotate <20, 0, -60> pigment { rgb <0.3, 0.8, 0.9> } finish { phong 0.5 } translate <1.6, 0.6, -2.2> }
