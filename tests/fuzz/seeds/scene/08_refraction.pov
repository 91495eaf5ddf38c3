// Refraction: a glass sphere (ior 1.5, filter) and a hollow-looking glass box rotated so
// that rays inside it undergo total internal reflection; a transparent ior 1.33 cylinder;
// glass with reflection. The background checker shows the bending.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }

camera { location <0, 2, -6> look_at <0, 0.8, 0> }
light_source { <-3, 8, -6>, rgb 1 }
background { rgb <0.2, 0.25, 0.35> }

plane { y, 0 pigment { checker rgb <1, 1, 1> rgb <0.2, 0.3, 0.8> scale 0.5 } }
box { <-6, 0, 3>, <6, 5, 3.2> pigment { checker rgb <1, 0.9, 0.5> rgb <0.8, 0.2, 0.1> scale 0.5 } }

sphere { <-1.6, 1, 0>, 1
  pigment { rgbf <0.95, 1, 0.95, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 120 reflection 0.08 }
  interior { ior 1.5 } }
// glass cube turned 45 degrees about y and tilted: strong total internal reflection
box { -0.7, 0.7
  rotate <35, 45, 0>
  translate <1.5, 1.1, 0>
  pigment { rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0 }
  interior { ior 1.5 } }
cylinder { <0, 0, -1.8>, <0, 1.4, -1.8>, 0.35
  pigment { rgbt <0.7, 1, 0.8, 0.8> }
  finish { ambient 0 diffuse 0.1 }
  interior { ior 1.33 } }
