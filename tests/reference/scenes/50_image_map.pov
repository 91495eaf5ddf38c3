// image_map: planar (tiled, once over a checker, scaled and rotated), spherical on a sphere,
// cylindrical on a cylinder, bilinear and normalized-distance interpolation, a paletted PNG
// with transmit per index and its tRNS alpha, filter all, and an RGBA PNG's alpha; the images
// are 8-bit sRGB-encoded PNGs (maps/make_maps.py), decoded as a 3.7 scene does.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
light_source { <-5, 5, -10>, rgb 1 }
background { rgb <0.2, 0.3, 0.5> }

// A wall behind everything shows the transparent parts.
plane { z, 2 pigment { checker rgb 0.9 rgb 0.3 } finish { ambient 1 diffuse 0 } }

// Top row: planar maps on squares.
box { <-3.9, 1.1, 0>, <-2.3, 2.7, 0.1>
  pigment { image_map { png "maps/colors8.png" } scale 1.6 translate <-3.9, 1.1, 0> }
  finish { ambient 1 diffuse 0 } }
box { <-2.1, 1.1, 0>, <-0.5, 2.7, 0.1>
  pigment { image_map { png "maps/colors8.png" interpolate 2 } scale 0.8 translate <-2.1, 1.1, 0> }
  finish { ambient 1 diffuse 0 } }
box { <-0.3, 1.1, 0>, <1.3, 2.7, 0.1>
  pigment { image_map { png "maps/colors8.png" interpolate 4 } scale 1.6 translate <-0.3, 1.1, 0> }
  finish { ambient 1 diffuse 0 } }
box { <1.5, 1.1, 0>, <3.9, 2.7, 0.1>
  pigment { image_map { png "maps/colors8.png" once } scale 1.2 rotate z*20 translate <2.2, 1.3, 0> }
  finish { ambient 0.6 diffuse 0.6 } }

// Middle row: a spherical map, a cylindrical map, palette transmit, filter all.
sphere { 0, 0.9
  pigment { image_map { png "maps/colors8.png" map_type 1 } }
  rotate y*30 translate <-3, 0, 0>
  finish { ambient 0.7 diffuse 0.5 } }
cylinder { <-1.1, -0.8, 0>, <-1.1, 0.8, 0>, 0.8
  pigment { image_map { png "maps/colors8.png" map_type 2 } scale <1, 1.6, 1> translate <0, -0.8, 0>
            rotate y*-40 translate <-1.1, 0, 0> }
  finish { ambient 0.7 diffuse 0.5 } }
box { <0.3, -0.8, 0>, <1.9, 0.8, 0.1>
  pigment { image_map { png "maps/palette4.png" transmit 0, 0.8 filter 2, 0.7 } scale 1.6 translate <0.3, -0.8, 0> }
  finish { ambient 1 diffuse 0 } }
box { <2.1, -0.8, 0>, <3.7, 0.8, 0.1>
  pigment { image_map { png "maps/colors8.png" filter all 0.6 } scale 1.6 translate <2.1, -0.8, 0> }
  finish { ambient 1 diffuse 0 } }

// Bottom row: an RGBA image's alpha over the wall; a map under transmit all.
box { <-3.9, -2.7, 0>, <-1.5, -1.1, 0.1>
  pigment { image_map { png "maps/alpha8.png" } scale <2.4, 1.6, 1> translate <-3.9, -2.7, 0> }
  finish { ambient 1 diffuse 0 } }
box { <-1.3, -2.7, 0>, <1.1, -1.1, 0.1>
  pigment { image_map { png "maps/colors8.png" transmit all 0.5 interpolate 2 } scale <2.4, 1.6, 1> translate <-1.3, -2.7, 0> }
  finish { ambient 1 diffuse 0 } }
