// height_field: a grey PNG flat and smooth, a palette PNG (heights from the indices), a colour
// PNG (red byte high, green byte low), a function with water_level, and one cut by a sphere
// in an intersection (its solid: below the surface).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0, 0> angle 50 }
light_source { <5, 10, -6>, rgb 1 }
background { rgb <0.4, 0.5, 0.7> }
plane { y, -1 pigment { checker rgb 1, rgb 0.4 } }
height_field { png "maps/height16.png" translate <-0.5, 0, -0.5> scale <2, 0.8, 2> translate <-3, -0.5, 1>
  pigment { rgb <1, 0.4, 0.3> } finish { phong 0.6 } }
height_field { png "maps/height16.png" smooth translate <-0.5, 0, -0.5> scale <2, 0.8, 2> translate <0, -0.5, 1>
  pigment { rgb <0.3, 0.9, 0.4> } finish { phong 0.6 } }
height_field { png "maps/palette4.png" translate <-0.5, 0, -0.5> scale <1.6, 0.5, 1.6> rotate <0, 20, 0> translate <3, -0.9, 1>
  pigment { rgb <0.4, 0.5, 1> } }
height_field { "maps/colors8.png" translate <-0.5, 0, -0.5> scale <1.6, 0.6, 1.6> translate <-2, -1, -2>
  pigment { rgb <0.9, 0.8, 0.3> } }
height_field { function 40, 40 { 0.5 + 0.4 * sin(x * 9) * cos(y * 7) } water_level 0.45 smooth
  translate <-0.5, 0, -0.5> scale <1.8, 0.9, 1.8> translate <0.4, -1, -2.5>
  pigment { rgb <0.8, 0.4, 0.9> } }
intersection {
  height_field { function 30, 30 { 0.3 + 0.6 * x * y } }
  sphere { <0.5, 0.2, 0.5>, 0.55 }
  translate <-0.5, 0, -0.5> scale 1.6 translate <2.7, -0.8, -2.2>
  pigment { rgb <0.9, 0.6, 0.2> } }
