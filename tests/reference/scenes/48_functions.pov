// User functions: the function pattern in pigments and a normal, declared functions calling
// each other, math.inc and functions.inc functions, a pattern function and a pigment function.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "functions.inc"
#include "math.inc"
camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
light_source { <-5, 5, -10>, rgb 1 }
background { rgb 0.2 }
#declare Ripple = function(a, b) { abs(sin(a * 3) * cos(b * 3)) }
#declare Rings = function { 0.5 + 0.5 * cos(3 * f_r(x, y, z)) }
#declare Box = function { f_rounded_box(x, y, z, 0.3, 1, 0.8, 1) }
#declare Stripes = function { pattern { gradient x scale 0.5 } }
#declare Tint = function { pigment { gradient y color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } }
#declare Poly = function(a) { sum(i, 1, 3, pow(a, i) / i) }
#declare F = finish { ambient 0.3 diffuse 0.7 }
box { <-4, 0, 0>, <-1.4, 3, 1> pigment { function { Ripple(x, y) } color_map { [0 rgb <1, 1, 0>] [1 rgb <0, 0.2, 0.6>] } } finish { F } }
box { <-1.3, 0, 0>, <1.3, 3, 1> pigment { function { Rings(x, y - 1.5, z) } } finish { F } }
box { <1.4, 0, 0>, <4, 3, 1>
  pigment { function { select(Box(x - 2.7, y - 1.5, 0), 1, 0) * 0.7 + Stripes(x, y, z) * 0.3 }
            color_map { [0 rgb <0.1, 0.4, 0.1>] [1 rgb <1, 0.9, 0.6>] } } finish { F } }
box { <-4, -3, 0>, <-1.4, -0.1, 1>
  pigment { function { Tint(x, y * 0.3, z).blue * 0.5 + even(floor(x * 2)) * 0.5 } } finish { F } }
box { <-1.3, -3, 0>, <1.3, -0.1, 1>
  pigment { function { max3(x, y + 2, 0) / 2 + (x > 0 & y > -1.5 | x < -1) * 0.25 } color_map { [0 rgb 0] [1 rgb <0.9, 0.5, 0.1>] } } finish { F } }
box { <1.4, -3, 0>, <4, -0.1, 1>
  pigment { function { Poly(x - 2.7) / 3 + 0.4 } color_map { [0 rgb <0.2, 0, 0.4>] [1 rgb <0.5, 1, 1>] } }
  normal { function { sin(x * 8) * 0.5 + 0.5 } 0.6 } finish { F } }
