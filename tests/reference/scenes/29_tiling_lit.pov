// tilings 24, 22 and 16 on lit, rotated boxes over a tiling 19 floor, with stepped caulk maps
// (type bands and the bevel between them).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 5, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-10, 15, -15>, rgb 1 }
background { rgb <0.2, 0.3, 0.5> }

#declare Five = color_map { [0 rgb <1, 0, 0>] [0.15 rgb <0.8, 0, 0>] [0.2 rgb 0]
                            [0.2 rgb <1, 1, 0>] [0.35 rgb <0.8, 0.8, 0>] [0.4 rgb 0]
                            [0.4 rgb <0, 1, 0>] [0.55 rgb <0, 0.8, 0>] [0.6 rgb 0]
                            [0.6 rgb <0, 1, 1>] [0.75 rgb <0, 0.8, 0.8>] [0.8 rgb 0]
                            [0.8 rgb <0, 0, 1>] [0.95 rgb <0, 0, 0.8>] [1 rgb 1] };
#declare Three = color_map { [0 rgb <1, 0.6, 0.2>] [0.25 rgb <0.8, 0.4, 0.1>] [1/3 rgb 0]
                             [1/3 rgb <0.9, 0.9, 0.9>] [0.58 rgb <0.7, 0.7, 0.7>] [2/3 rgb 0]
                             [2/3 rgb <0.3, 0.4, 1>] [0.92 rgb <0.2, 0.3, 0.7>] [1 rgb 1] };
plane { y, 0 pigment { tiling 19 color_map { Three } scale 0.4 } finish { ambient 0.3 diffuse 0.7 } }
box { -1, 1 pigment { tiling 24 color_map { Five } scale 0.2 } finish { ambient 0.3 diffuse 0.7 }
  rotate <-30, 20, 0> translate <-2.4, 1.2, 0> }
box { -1, 1 pigment { tiling 22 color_map { Three } scale 0.25 rotate x*90 } finish { ambient 0.3 diffuse 0.7 }
  rotate <10, -35, 0> translate <0, 1.1, 0.5> }
box { -1, 1 pigment { tiling 16 color_map { Three } scale 0.25 rotate <90, 0, 30> } finish { ambient 0.3 diffuse 0.7 }
  rotate <-20, 40, 15> translate <2.4, 1.2, 0> }
