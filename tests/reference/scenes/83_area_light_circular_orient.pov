// circular and orient area lights: a 5x5 circular light, a 4x4 circular orient one (facing
// each lit point, axis2 along world z projected) and a 6x6 orient one (orient implies circular).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 6, -5> look_at <0, 0, 0.3> }
light_source { <-2, 4, -1> rgb 0.4 area_light <2, 0, 0>, <0, 0, 2>, 5, 5 circular }
light_source { <3, 2, -1> rgb 0.4 area_light <2, 0, 0>, <0, 0, 2>, 4, 4 circular orient }
light_source { <0, 3, 3> rgb 0.3 area_light <1.5, 1.5, 0>, <0, 0, 2.1>, 6, 6 orient adaptive 1 }
plane { y, 0 pigment { rgb 1 } }
cylinder { <0, 0, 0>, <0, 1.5, 0>, 0.06 pigment { rgb <1, 0.2, 0.2> } }
sphere { <-1.2, 0.5, 1>, 0.5 pigment { rgb <0.2, 0.4, 1> } }
box { <0.8, 0, 0.8>, <1.6, 0.8, 1.6> pigment { rgb <0.3, 1, 0.4> } }
