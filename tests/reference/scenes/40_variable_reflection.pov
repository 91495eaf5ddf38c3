// Variable reflection: fresnel spheres (ior 1.5 and 2.4, one colour and min/max), falloff
// without fresnel, reflection metallic and exponent, the old reflection_exponent, on a
// checker floor under a sky gradient of two planes.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.2, -7> look_at <0, 0.9, 0> }
light_source { <-5, 9, -6>, rgb 1 }
background { rgb <0.35, 0.55, 0.85> }

plane { y, 0
  pigment { checker rgb <0.9, 0.9, 0.85> rgb <0.1, 0.15, 0.2> }
  finish { reflection { 0, 0.8 fresnel } } interior { ior 1.33 } }
plane { z, 12 pigment { checker rgb <0.9, 0.4, 0.1> rgb <0.1, 0.3, 0.8> scale 2 } }
sphere { <-2.4, 1, 0>, 1
  pigment { rgb 0 }
  finish { ambient 0 diffuse 0 reflection { 1 fresnel } } interior { ior 1.5 } }
sphere { <0, 1, 0.5>, 1
  pigment { rgb <0.1, 0.05, 0> }
  finish { reflection { 0.05, 1 fresnel on } phong 0.6 } interior { ior 2.4 } }
sphere { <2.4, 1, 0>, 1
  pigment { rgb <0.2, 0.1, 0.05> }
  finish { diffuse 0.4 reflection { 0.1, 0.9 falloff 3 } } }
sphere { <-1.2, 0.45, -2>, 0.45
  pigment { rgb <0.9, 0.6, 0.1> }
  finish { ambient 0.05 diffuse 0.3 reflection { 0.8 metallic 1 } specular 0.5 metallic } }
sphere { <1.2, 0.45, -2>, 0.45
  pigment { rgb <0.3, 0.8, 0.4> }
  finish { diffuse 0.5 reflection { 0.7 exponent 2 } } }
sphere { <0, 0.35, -2.8>, 0.35
  pigment { rgb <0.6, 0.2, 0.7> }
  finish { diffuse 0.5 reflection 0.6 reflection_exponent 0.5 } }
