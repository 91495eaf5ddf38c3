// CSG operators on opaque objects: union (inner surfaces invisible from outside),
// intersection, difference (cut faces take the subtracted object's pigment), inverse,
// difference with several subtrahends, and a CSG-level pigment inherited by bare children.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -6> look_at <0, 0.5, -0.3> }
light_source { <-5, 9, -7>, rgb 1 }
light_source { <5, 4, -6>, rgb 0.3 shadowless }
background { rgb <0.1, 0.12, 0.2> }

// union: red sphere + blue box, union-level pigment reaches only the bare cylinder
union {
  sphere { <0, 0.6, 0>, 0.7 pigment { rgb <1, 0.25, 0.2> } }
  box { <-0.5, 0, -0.9>, <0.9, 0.6, 0.5> pigment { rgb <0.2, 0.4, 1> } }
  cylinder { <-0.8, 0, 0.2>, <-0.8, 1.6, 0.2>, 0.2 }
  pigment { rgb <1, 1, 0.3> }
  translate <-2.7, 0, 0.5>
}
// intersection of a box and a sphere (a rounded cube)
intersection {
  box { -0.65, 0.65 pigment { rgb <0.3, 1, 0.4> } }
  sphere { 0, 0.85 pigment { rgb <1, 0.5, 0.1> } }
  rotate <15, 30, 0>
  translate <0, 0.9, 0.8>
}
// difference: box minus sphere minus cylinder; cut faces are yellow / cyan
difference {
  box { <-0.7, 0, -0.7>, <0.7, 1.4, 0.7> pigment { rgb <0.85, 0.85, 0.85> } }
  sphere { <0.7, 1.4, -0.7>, 0.75 pigment { rgb <1, 0.9, 0.1> } }
  cylinder { <-1, 0.5, 0>, <1, 0.5, 0>, 0.3 pigment { rgb <0.1, 0.9, 1> } }
  rotate y*-20
  translate <2.5, 0, 0.3>
}
// intersection with an inverse sphere = difference
intersection {
  sphere { 0, 0.6 pigment { rgb <1, 0.3, 1> } }
  sphere { <0.35, 0.3, -0.35>, 0.45 inverse pigment { rgb <0.3, 1, 0.3> } }
  translate <0.3, 0.6, -2.2>
}
// inverse on a CSG node: a slab minus an (inverted) union of a sphere and a cylinder
intersection {
  box { <-1.2, 0, -0.4>, <-0.2, 0.3, 0.4> pigment { rgb <1, 0.6, 0.5> } }
  union { sphere { <-0.7, 0.3, 0>, 0.25 } cylinder { <-0.7, -1, 0>, <-0.7, 1, 0>, 0.1 } inverse
          pigment { rgb <0.2, 0.2, 1> } }
  translate <-1, 0, -2.2>
}
plane { y, 0 pigment { rgb <0.55, 0.5, 0.45> } }
