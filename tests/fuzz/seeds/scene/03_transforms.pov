// Transforms: rotate (x then y then z), non-uniform scale, translate, matrix (shear),
// and transforms on CSG nodes composed with transforms on their children.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.2, -6.2> look_at <0, 0.5, -0.8> }
light_source { <-6, 10, -8>, rgb 1 }
background { rgb 0.15 }

// A rotated, non-uniformly scaled box.
box { -1, 1 scale <0.8, 0.4, 0.6> rotate <30, 40, 20> translate <-2.6, 1.2, 0>
  pigment { rgb <1, 0.3, 0.2> } }
// A sheared cube through a matrix.
box { <0, 0, 0>, <1, 1, 1>
  matrix < 1, 0, 0,
           0.6, 1, 0,
           0, 0, 1,
           -0.8, 0, 0 >
  translate <0, 0, -0.5>
  pigment { rgb <0.3, 1, 0.3> } }
// An ellipsoid: scaled sphere.
sphere { 0, 1 scale <0.5, 1.1, 0.5> rotate z*-35 translate <2.5, 1.2, 0> pigment { rgb <0.3, 0.4, 1> } }
// Nested transforms inside a CSG: the union is rotated and moved as a whole.
union {
  box { <-0.6, -0.1, -0.6>, <0.6, 0.1, 0.6> }
  cylinder { <0, 0, 0>, <0, 0.8, 0>, 0.15 scale <1, 1.2, 1> }
  sphere { <0, 0, 0>, 0.3 translate y*1.05 scale <1.5, 1, 1> }
  pigment { rgb <1, 0.9, 0.3> }
  rotate <-20, 0, 15>
  scale 0.9
  translate <-0.5, 0.2, -2.5>
}
difference {
  box { -0.5, 0.5 }
  sphere { 0, 0.4 scale <1, 1, 2> rotate x*30 }
  pigment { rgb <0.9, 0.5, 1> }
  rotate <0, -30, 0>
  translate <1.8, -0.2, -2.5>
}
plane { y, -0.8 pigment { rgb 0.6 } }
