// average of textures (each lit on its own, then weighted), material_map (a palette PNG's
// index picks the texture, modulo the count; a non-palette image's red value), a finish and
// a pigment on a layered texture identifier (they edit its top layer), and function images
// (a float function and a pigment function) in image_map.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
light_source { <-5, 5, -10>, rgb 1 }
background { rgb <0.2, 0.3, 0.5> }

// Top row: averages.
#declare T_Red = texture { pigment { rgb <1, 0, 0> } finish { ambient 0.2 diffuse 0.8 } }
#declare T_Stripes = texture { pigment { gradient x color_map { [0 rgb 0] [1 rgb <0, 0.8, 1>] } scale 0.5 }
                               finish { phong 1 } }
sphere { <-2.6, 1.6, 0>, 1.1 texture { average texture_map { [T_Red] [T_Stripes] } } }
sphere { <0, 1.6, 0>, 1.1 texture { average texture_map { [3 T_Red] [1 T_Stripes] } } }
box { <1.5, 0.5, 0>, <3.7, 2.7, 0.5>
  texture { average texture_map { [1 pigment { checker rgb 1 rgb 0 scale 0.5 } finish { ambient 1 diffuse 0 }]
                                  [1 pigment { rgbt <1, 1, 0, 0.6> } finish { ambient 0 diffuse 1 }] } } }

// Bottom row: material maps, a layered texture edited, function images.
box { <-3.9, -2.7, 0>, <-2.1, -0.9, 0.1>
  texture { material_map { png "maps/palette4.png"
              texture { pigment { rgb <1, 0.5, 0> } finish { ambient 1 diffuse 0 } }
              texture { pigment { gradient y color_map { [0 rgb 0] [1 rgb 1] } scale 0.2 } }
              texture { pigment { rgb <0, 0.3, 1> } finish { phong 1 } } }
            scale 1.8 translate <-3.9, -2.7, 0> } }
box { <-1.9, -2.7, 0>, <-0.1, -0.9, 0.1>
  texture { material_map { png "maps/colors8.png" interpolate 2
              texture { pigment { rgb <0.9, 0.9, 0.2> } }
              texture { pigment { rgb <0.1, 0.1, 0.5> } } }
            scale 1.8 translate <-1.9, -2.7, 0> } }
#declare T_Layers = texture { pigment { rgb <0.2, 0.8, 0.3> } }
                    texture { pigment { checker rgbt <1, 1, 1, 1> rgbt <0.8, 0.1, 0.1, 0.3> scale 0.3 } }
sphere { <1, -1.8, 0>, 0.85 texture { T_Layers finish { ambient 0.6 diffuse 0.4 } } }
box { <2.1, -2.7, 0>, <2.9, -0.9, 0.1>
  pigment { image_map { function 16, 16 { abs(sin(x * 6) * cos(y * 4)) } } scale <0.8, 1.8, 1> translate <2.1, -2.7, 0> }
  finish { ambient 1 diffuse 0 } }
box { <3.0, -2.7, 0>, <3.9, -0.9, 0.1>
  pigment { image_map { function 8, 8 { pigment { radial frequency 3 color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } translate <0.5, 0, 0.5> } } interpolate 2 }
            scale <0.9, 1.8, 1> translate <3.0, -2.7, 0> }
  finish { ambient 1 diffuse 0 } }
