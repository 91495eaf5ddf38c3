// projected_through on a point light and a shadowless area light (soft edges): light only along
// rays that cross the object; what lies between the light and the object casts no shadow, what
// lies between the object and the lit point does.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 6, -7> look_at <0, 0, 0> }
#declare Window = union {
  sphere { <-1.5, 3, 0>, 0.6 }
  box { <0.6, 2.6, -0.6>, <2.2, 3.4, 0.6> }
}
light_source { <0, 8, 0> rgb 1.2 projected_through { Window } }
light_source { <-4, 6, -3> rgb 0.5 shadowless area_light <1.5, 0, 0>, <0, 0, 1.5>, 4, 4 projected_through { sphere { <-2, 0, -1>, 2.5 } } }
light_source { <0, 6, -6> rgb 0.15 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
// Between the light and the window: no shadow for the first light.
sphere { <0.7, 6, 0>, 0.3 pigment { rgb <1, 0.3, 0.2> } }
// Between the window and the floor: a shadow inside the spot.
cylinder { <1.2, 0, 0>, <1.2, 1.2, 0>, 0.25 pigment { rgb <0.2, 0.8, 0.3> } }
object { Window pigment { rgbt <0.6, 0.6, 1, 0.7> } }
