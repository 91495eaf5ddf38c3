// tiling 1, 2, 3 and 5 (squares, hexagons, triangles, rhombi) with caulk colour maps, on the
// x-z plane seen from above and on a lit, rotated box.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 10, -4> look_at <0, 0, 0.3> angle 55 }
light_source { <-10, 15, -15>, rgb 1 }
background { rgb <0.2, 0.3, 0.5> }

#declare Caulk = color_map { [0 rgb <0.9, 0.6, 0.2>] [0.8 rgb <0.8, 0.4, 0.1>] [0.8 rgb 1] [1 rgb 1] };
#declare Three = color_map { [0 rgb <1, 0, 0>] [0.25 rgb <0.8, 0, 0>] [1/3 rgb 0]
                             [1/3 rgb <0, 1, 0>] [0.58 rgb <0, 0.7, 0>] [2/3 rgb 0]
                             [2/3 rgb <0, 0, 1>] [0.92 rgb <0, 0, 0.7>] [1 rgb 1] };
#declare Flat = finish { ambient 1 diffuse 0 };
box { <-2.9, -0.1, -2.9>, <-0.1, 0, -0.1> pigment { tiling 1 color_map { Caulk } scale 0.6 } finish { Flat } }
box { <0.1, -0.1, -2.9>, <2.9, 0, -0.1> pigment { tiling 2 color_map { Caulk } scale 0.5 rotate y*10 } finish { Flat } }
box { <-2.9, -0.1, 0.1>, <-0.1, 0, 2.9> pigment { tiling 3 color_map { [0 rgb 1] [0.5 rgb 0.3] [0.5 rgb <1, 0.5, 0>] [1 rgb 0] } scale 0.7 } finish { Flat } }
box { <0.1, -0.1, 0.1>, <2.9, 0, 2.9> pigment { tiling 5 color_map { Three } scale 0.6 translate <0.2, 0, 0.1> } finish { Flat } }
box { -0.6, 0.6 pigment { tiling 5 color_map { Three } scale 0.3 } finish { ambient 0.3 diffuse 0.7 }
  rotate <20, 30, 10> translate <0, 1.5, 0> }
