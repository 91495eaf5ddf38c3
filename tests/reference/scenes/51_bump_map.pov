// bump_map: a grey height field (maps/height16.png) on a lit plane and sphere, bump_size,
// interpolate 2, once, a paletted image with use_index, a scaled map (the tilt follows the
// height step per pixel, not the scale).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
light_source { <-20, 20, -20>, rgb 1 }
light_source { <20, -5, -10>, rgb 0.3 }
background { rgb <0.2, 0.3, 0.5> }

#declare F = finish { ambient 0.1 diffuse 0.9 phong 0.4 }
box { <-3.9, 0.2, 0>, <-1.3, 2.8, 0.1> pigment { rgb 0.8 } finish { F }
  normal { bump_map { png "maps/height16.png" } scale 2.61 translate <-3.9, 0.2, 0> } }
box { <-1.1, 0.2, 0>, <1.5, 2.8, 0.1> pigment { rgb 0.8 } finish { F }
  normal { bump_map { png "maps/height16.png" bump_size 3 interpolate 2 } scale 2.61 translate <-1.1, 0.2, 0> } }
box { <1.7, 0.2, 0>, <3.9, 2.8, 0.1> pigment { rgb 0.8 } finish { F }
  normal { bump_map { png "maps/height16.png" once bump_size 2 } scale 1.31 translate <2, 0.5, 0> } }
box { <-3.9, -2.8, 0>, <-1.3, -0.2, 0.1> pigment { rgb 0.8 } finish { F }
  normal { bump_map { png "maps/palette4.png" use_index bump_size 4 } scale 1.31 translate <-3.9, -2.8, 0> } }
sphere { <0.2, -1.5, 0>, 1.3 pigment { rgb <0.9, 0.7, 0.4> } finish { F }
  normal { bump_map { png "maps/height16.png" map_type 1 bump_size 2 interpolate 2 } } translate <0.2, -1.5, 0> }
box { <1.7, -2.8, 0>, <3.9, -0.2, 0.1> pigment { rgb 0.8 } finish { F }
  normal { bump_map { png "maps/height16.png" bump_size 1.5 } scale 0.553 translate <1.7, -2.8, 0> } }
