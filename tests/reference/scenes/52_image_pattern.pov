// image_pattern: the grey value of an image as a pattern, with a colour map (nearest and
// interpolate 2), a pigment map, use_alpha as a texture mask (texture_map), use_index on a
// paletted image, and as a normal's pattern.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
light_source { <-20, 20, -20>, rgb 1 }
background { rgb <0.2, 0.3, 0.5> }

plane { z, 2 pigment { checker rgb 0.9 rgb 0.3 } finish { ambient 1 diffuse 0 } }

box { <-3.9, 0.2, 0>, <-1.3, 2.8, 0.1>
  pigment { image_pattern { png "maps/height16.png" }
            color_map { [0 rgb <0, 0, 0.4>] [0.5 rgb <1, 0.2, 0>] [1 rgb <1, 1, 0.6>] }
            scale 2.61 translate <-3.9, 0.2, 0> }
  finish { ambient 1 diffuse 0 } }
box { <-1.1, 0.2, 0>, <1.5, 2.8, 0.1>
  pigment { image_pattern { png "maps/height16.png" interpolate 2 }
            pigment_map { [0 checker rgb 0, rgb <0, 1, 0> scale 0.2] [1 rgb <1, 0.5, 0.5>] }
            scale 2.61 translate <-1.1, 0.2, 0> }
  finish { ambient 1 diffuse 0 } }
box { <1.7, 0.2, 0>, <3.9, 2.8, 0.1>
  texture { image_pattern { png "maps/alpha8.png" use_alpha }
            texture_map { [0 pigment { rgb <1, 0.3, 0.1> } finish { ambient 1 diffuse 0 }]
                          [1 pigment { rgbt 1 } finish { ambient 1 diffuse 0 }] }
            scale 2.21 translate <1.7, 0.2, 0> } }
box { <-3.9, -2.8, 0>, <-1.3, -0.2, 0.1>
  pigment { image_pattern { png "maps/palette4.png" use_index }
            color_map { [0 rgb 0] [3/255 rgb 1] }
            scale 2.61 translate <-3.9, -2.8, 0> }
  finish { ambient 1 diffuse 0 } }
box { <-1.1, -2.8, 0>, <1.5, -0.2, 0.1> pigment { rgb 0.8 } finish { ambient 0.1 diffuse 0.9 }
  normal { image_pattern { png "maps/height16.png" interpolate 2 } 1.5 scale 2.61 translate <-1.1, -2.8, 0> } }
