// noise_generator 3 (measured gradient noise, core/texture/noise_gen3_tables.h) in the
// scalar-noise pigments: bozo, spotted, granite, wrinkles, dents, crackle solid, on flat
// ambient-only tiles, set globally; one tile sets it in the pigment under global 1.
#version 3.7;
global_settings { assumed_gamma 1.0 noise_generator 3 }

camera { orthographic location <0, 0, -10> look_at <0, 0, 0> right 8*x up 6*y }
#declare Flat = finish { ambient 1 diffuse 0 }
#declare Map = color_map { [0 rgb <0.05, 0.1, 0.4>] [0.5 rgb <0.9, 0.8, 0.3>] [1 rgb <0.6, 0.1, 0.05>] }
#macro Tile(P, X, Y)
  box { <X - 1.3, Y - 1.3, 0>, <X + 1.3, Y + 1.3, 0.1> pigment { P } finish { Flat } }
#end
Tile(pigment { bozo color_map { Map } scale 0.4 }, -2.7, 1.5)
Tile(pigment { spotted color_map { Map } scale 0.15 translate 100 }, 0, 1.5)
Tile(pigment { granite color_map { Map } scale 2 }, 2.7, 1.5)
Tile(pigment { wrinkles color_map { Map } scale 0.7 translate <-1500, 2100, 7> }, -2.7, -1.5)
Tile(pigment { dents color_map { Map } scale 0.5 }, 0, -1.5)
Tile(pigment { crackle solid color_map { Map } scale 0.6 }, 2.7, -1.5)
