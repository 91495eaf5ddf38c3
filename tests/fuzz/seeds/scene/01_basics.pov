// Basics: default camera vectors (right 1.33, direction z) moved with location/look_at,
// one point light, background, diffuse + ambient shading of spheres on a plane.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1, -5> look_at <0, 0.4, 0> }
light_source { <-5, 8, -6>, color rgb <1, 1, 1> }
background { color rgb <0.2, 0.3, 0.5> }

sphere { <0, 0.5, 0>, 1.2 pigment { color rgb <1, 0.3, 0.2> } }
sphere { <-2.1, 0.2, 1>, 0.7
  pigment { rgb <0.2, 0.8, 0.3> }
  finish { ambient 0.3 diffuse 0.4 } }
sphere { <2.1, 0.2, 1>, 0.7
  pigment { rgb 1 }
  finish { ambient 0 diffuse 0.9 } }
plane { y, -0.5 pigment { rgb <0.8, 0.8, 0.7> } }
