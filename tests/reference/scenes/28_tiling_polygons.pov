// tilings 7 to 20, 22 and 23 (octagons, squares and triangles, bricks, pinwheels, framed
// squares, 3.4.6.4, snub hexagonal, dodecagons) with colour maps, a 4 x 4 grid of flat boxes
// seen from above.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { orthographic location <0, 10, 0> direction -y right 8.4*x up 6.3*z }
background { rgb <0.2, 0.3, 0.5> }

#declare Ramp = color_map { [0 rgb <1, 0.9, 0.6>] [0.45 rgb <0.9, 0.3, 0.1>] [0.5 rgb <0.2, 0.6, 0.3>]
                            [0.95 rgb <0.1, 0.2, 0.6>] [1 rgb 1] };
#declare Flat = finish { ambient 1 diffuse 0 };
#declare Numbers = array[16] { 7, 8, 9, 10, 11, 12, 13, 15, 16, 17, 18, 19, 20, 22, 23, 14 };
#for (K, 0, 15)
  #declare X = -3.15 + 2.1 * mod(K, 4);
  #declare Z = 2.36 - 1.575 * floor(K / 4);
  box { <X - 1, -0.1, Z - 0.74>, <X + 1, 0, Z + 0.74>
    pigment { tiling Numbers[K] color_map { Ramp } scale 0.3 translate <X + 0.013, 0, Z + 0.021> }
    finish { Flat } }
#end
