// clipped_by and bounded_by: a sphere clipped by a plane (open: its inside shows), a box clipped
// by a sphere, a clipped torus inside a union with a transform given after the clip, a
// clipped cylinder in an intersection, a bounded quartic and a union clipped by its bound.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.3, 0> angle 50 }
light_source { <5, 10, -6>, rgb 1 }
background { rgb <0.4, 0.5, 0.7> }
plane { y, -1 pigment { checker rgb 1, rgb 0.4 } }
sphere { 0, 1 clipped_by { plane { <0, 1, -1>, 0.2 } }
  translate <-2.7, 0.2, 0.5> pigment { rgb <1, 0.4, 0.3> } finish { phong 0.6 } }
box { -0.9, 0.9 clipped_by { sphere { 0, 1.15 } }
  rotate <0, 30, 0> translate <0, 0, 0.5> pigment { rgb <0.3, 0.9, 0.4> } finish { specular 0.5 } }
union {
  torus { 0.8, 0.25 translate x clipped_by { box { <0, -1, -2>, <3, 1, 2> } } rotate <-60, 0, 0> }
  sphere { <1, 0, 0>, 0.3 }
  translate <1.4, 0, 0.3> pigment { rgb <0.4, 0.5, 1> } finish { phong 0.5 } }
intersection {
  cylinder { <0, -0.8, 0>, <0, 0.8, 0>, 0.7 clipped_by { plane { x, 0.3 } } }
  sphere { 0, 0.9 }
  translate <-0.8, 0, -2.3> pigment { rgb <0.9, 0.8, 0.3> } finish { phong 0.4 } }
// x^4 + y^4 + z^4 = 1 bounded by a smaller sphere: seen only along rays that meet the sphere,
// but there whole. POV-Ray removes bounded_by from the simple primitives (sphere, box, quadric
// ...) and keeps it on polynomials and CSG.
quartic { <1,0,0,0,0,0,0,0,0,0, 0,0,0,0,0,0,0,0,0,0, 1,0,0,0,0,0,0,0,0,0, 1,0,0,0,-1>
  bounded_by { sphere { 0, 1.1 } }
  scale 0.7 translate <1.9, 0, -2> pigment { rgb <0.9, 0.5, 0.9> } finish { phong 0.4 } }
// clipped_by { bounded_by }: the bound clips too.
union { sphere { <-0.3, 0, 0>, 0.5 } sphere { <0.3, 0, 0>, 0.5 }
  bounded_by { box { -1, <1, 0.25, 1> } } clipped_by { bounded_by }
  translate <-2.6, -0.5, -2.2> pigment { rgb <0.3, 0.8, 0.9> } finish { phong 0.4 } }
