// union vs merge with transparent children: the union shows the inner surfaces of two
// overlapping rgbt spheres, the merge does not; rgbf filters, rgbt transmits. Also an
// rgbft disc. ior 1 everywhere, so rays pass straight (continued rays).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1, -6> look_at <0, 0.8, 0> }
light_source { <-4, 8, -6>, rgb 1 }
background { rgb <0.3, 0.3, 0.35> }

// striped wall behind, so filtering and transmission show
box { <-5, -1, 2>, <5, 4, 2.2>
  pigment { checker rgb <1, 1, 1> rgb <0.1, 0.1, 0.1> scale 0.7 }
  finish { ambient 0.4 diffuse 0.5 } }

union {
  sphere { <-0.45, 0, 0>, 0.8 }
  sphere { < 0.45, 0, 0>, 0.8 }
  pigment { rgbt <1, 0.4, 0.3, 0.6> }
  translate <-1.7, 1.2, 0>
}
merge {
  sphere { <-0.45, 0, 0>, 0.8 }
  sphere { < 0.45, 0, 0>, 0.8 }
  pigment { rgbt <1, 0.4, 0.3, 0.6> }
  translate <1.7, 1.2, 0>
}
union {
  sphere { <-0.35, 0, 0>, 0.5 }
  sphere { < 0.35, 0, 0>, 0.5 }
  pigment { rgbf <0.3, 0.6, 1, 0.8> }
  translate <-1.5, -0.2, -1>
}
merge {
  sphere { <-0.35, 0, 0>, 0.5 }
  sphere { < 0.35, 0, 0>, 0.5 }
  pigment { rgbf <0.3, 0.6, 1, 0.8> }
  translate <1.5, -0.2, -1>
}
disc { <0, 0.5, -1.5>, <0, 0, -1>, 0.5 pigment { rgbft <1, 1, 0, 0.3, 0.4> } }
plane { y, -0.8 pigment { rgb 0.5 } }
