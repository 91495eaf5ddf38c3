// crackle and cells at POV-Ray's feature points (core/texture/patterns/crackle_points.h):
// metrics 1, 2, 3 and 0.7, form, offset (also negative), solid, cells, far and negative
// coordinates, on flat ambient-only tiles; one lit tile with a crackle normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { orthographic location <0, 0, -10> look_at <0, 0, 0> right 8*x up 6*y }
light_source { <-30, 40, -50> rgb 1 }
#declare Flat = finish { ambient 1 diffuse 0 }
#declare Map = color_map { [0 rgb <0.05, 0.1, 0.4>] [0.5 rgb <0.9, 0.8, 0.3>] [1 rgb <0.6, 0.1, 0.05>] }
#macro Tile(P, X, Y)
  box { <X - 1.3, Y - 1.3, 0>, <X + 1.3, Y + 1.3, 0.1> pigment { P } finish { Flat } }
#end
Tile(pigment { crackle metric 1 form <0.6, 0.3, 0> color_map { Map } scale 0.5 translate <-4500, 300, 17> }, -2.7, 1.5)
Tile(pigment { crackle metric 3 offset 0.3 form <0.5, 0.5, 0.4> color_map { Map } scale 0.4 }, 0, 1.5)
Tile(pigment { crackle solid color_map { Map } scale 0.3 translate <1e5, -2e4, 3.3> }, 2.7, 1.5)
Tile(pigment { cells color_map { Map } scale 0.2 translate <-1000.1, 4095.5, -7> }, -2.7, -1.5)
Tile(pigment { crackle metric 0.7 offset -0.05 form <0, 0, 1> color_map { Map } scale 0.6 }, 0, -1.5)
box { <1.4, -2.8, 0>, <4, -0.2, 0.1>
  texture { pigment { rgb <0.9, 0.8, 0.6> } normal { crackle 0.8 scale 0.5 } finish { ambient 0.1 diffuse 0.8 } } }
