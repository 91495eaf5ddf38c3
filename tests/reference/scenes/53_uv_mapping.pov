// uv_mapping: image maps and patterns on the uv coordinates of a sphere, boxes (the six
// faces' cross layout, seen from two sides) and a torus; a scaled object keeps its uv
// texture; uv_mapping in a pigment, a normal and a texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 4, -10> look_at <0, 0.3, 0> angle 50 }
light_source { <-10, 15, -15>, rgb 1 }
background { rgb <0.2, 0.3, 0.5> }

sphere { 0, 1 pigment { uv_mapping image_map { png "maps/colors8.png" } }
  finish { ambient 0.6 diffuse 0.5 } rotate y*30 translate <-3, 1, 0> }
sphere { 0, 1 pigment { uv_mapping checker rgb 0.1, rgb 1 scale <0.125, 0.25, 1> }
  finish { ambient 0.6 diffuse 0.5 } scale 0.8 translate <-0.8, 1, 0> }
box { -1, 1 pigment { uv_mapping image_map { png "maps/colors8.png" } }
  finish { ambient 0.6 diffuse 0.5 } rotate <20, 35, 0> translate <1.5, 1, 0> }
box { <-1, -0.5, -1>, <1, 0.5, 1>
  texture { uv_mapping pigment { image_map { png "maps/colors8.png" interpolate 2 } } finish { ambient 0.6 diffuse 0.5 } }
  rotate <-25, 210, 0> translate <4, 1, 1> }
torus { 1, 0.4 pigment { uv_mapping image_map { png "maps/colors8.png" } }
  finish { ambient 0.6 diffuse 0.5 } rotate x*-50 translate <-2.2, -1, -1> }
sphere { 0, 1 pigment { rgb 0.8 } normal { uv_mapping gradient x 1 scale 0.1 }
  finish { ambient 0.2 diffuse 0.8 } translate <0.8, -1.2, -1> }
