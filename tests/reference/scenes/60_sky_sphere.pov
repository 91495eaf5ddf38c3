// sky_sphere: two pigment layers (the upper one filtering and transmitting), rotated and
// with emission, seen directly and in a mirror sphere; a declared sky used by name.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -4> look_at <0, 1.2, 0> angle 70 }
light_source { <3, 5, -4> rgb 1 }
background { rgb <0.2, 0.1, 0> }
#declare Sky = sky_sphere {
  pigment { gradient y color_map { [0 rgb <0.1, 0.2, 0.6>] [1 rgb <0.8, 0.9, 1>] } scale 2 translate -1 }
  pigment { checker rgbf <1, 0.5, 0.2, 0.6> rgbt <0, 0, 0, 1> scale 0.25 }
  rotate <0, 20, 10>
  emission rgb <1.2, 1, 0.9>
}
sky_sphere { Sky }
sphere { <0, 0.8, 0>, 0.8 pigment { rgb 0.2 } finish { reflection 0.8 phong 1 } }
plane { y, -0.5 pigment { checker rgb 0.7 rgb 0.3 } }
