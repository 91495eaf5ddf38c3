// wood's classic turbulence (measured: x and y each move by sin(2 pi amount (coordinate + D)),
// D the vector turbulence), flat ambient-only tiles: amounts from 0.02 to 0.4, per axis,
// octaves and lambda, with the default triangle wave and ramp_wave.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { orthographic location <0, 0, -10> look_at <0, 0, 0> right 8*x up 6*y }
#declare Flat = finish { ambient 1 diffuse 0 }
#declare Map = color_map { [0 rgb <0.35, 0.15, 0.05>] [0.7 rgb <0.85, 0.6, 0.3>] [1 rgb <0.95, 0.8, 0.5>] }
#macro Tile(P, X, Y)
  box { <X - 1.3, Y - 1.3, 0>, <X + 1.3, Y + 1.3, 0.1> pigment { P } finish { Flat } }
#end
Tile(pigment { wood turbulence 0.02 color_map { Map } scale 0.3 }, -2.7, 1.5)
Tile(pigment { wood turbulence 0.1 color_map { Map } scale 0.3 }, 0, 1.5)
Tile(pigment { wood turbulence 0.4 octaves 3 color_map { Map } scale 0.5 }, 2.7, 1.5)
Tile(pigment { wood turbulence <0.05, 0.2, 1> ramp_wave color_map { Map } scale 0.4 translate <1, 0.5, 0> }, -2.7, -1.5)
Tile(pigment { wood turbulence 0.1 octaves 4 lambda 3 color_map { Map } scale 0.2 rotate <0.125, 0.125, 0> }, 0, -1.5)
Tile(pigment { wood turbulence 0.06 omega 0.7 color_map { Map } scale 0.25 rotate 60*x translate <3, -2, 0> }, 2.7, -1.5)
