// Object modifiers that hide surfaces from some rays: no_image (not seen by the camera, also
// not through glass, but in mirrors and in shadows), no_reflection (seen, not in mirrors),
// double_illuminate (a disc lit from behind), no_radiosity (accepted).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 2.2, -6> look_at <0, 0.8, 0> angle 50 }
light_source { <-4, 7, -5> rgb 1 }
light_source { <3, 6, 6> rgb 0.6 }
background { rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { checker rgb 0.85, rgb 0.35 } finish { ambient 0.1 diffuse 0.7 } }
// the mirror behind everything
box { <-4, 0, 2>, <4, 3, 2.1> pigment { rgb 0.1 } finish { reflection 0.85 ambient 0 diffuse 0.1 } }
// seen only in the mirror and by its shadow
sphere { <-2, 0.7, 0>, 0.7 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.6 } no_image }
// seen directly, absent from the mirror
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> rotate y*30 pigment { rgb <0.2, 0.8, 0.3> } no_reflection no_radiosity }
// glass before a no_image cylinder: the cylinder is not seen through the glass either
sphere { <2, 0.8, -1.5>, 0.75 pigment { rgbf <1, 1, 1, 0.9> } finish { phong 0.8 } interior { ior 1.3 } }
cylinder { <2, 0, 0.3>, <2, 2.5, 0.3>, 0.3 pigment { rgb <0.9, 0.8, 0.1> } no_image }
// seen from below, lit from above: lit with double_illuminate, dark with `double_illuminate off`
disc { <-1, 2.3, -1>, <0, 1, 0.8>, 0.45 pigment { rgb <0.9, 0.6, 0.9> } double_illuminate }
disc { <1, 2.3, -1>, <0, 1, 0.8>, 0.45 pigment { rgb <0.9, 0.6, 0.9> } double_illuminate off }
// a union's flag applies to its members
union { sphere { <0.6, 0.25, -2>, 0.25 } sphere { <1.1, 0.25, -2>, 0.25 } pigment { rgb 1 } no_image }
