// rainbow: two rainbows (one with arc_angle, falloff_angle, a tilted up, filter and transmit in
// its colour map; one of distance 20 seen on the floor), averaged where they overlap.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -6> look_at <0, 2, 0> angle 90 }
light_source { <3, 5, -4> rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
rainbow {
  angle 42.5 width 5 distance 1e6 direction <-0.2, -0.2, 1>
  arc_angle 120 falloff_angle 40 up <0.1, 1, 0>
  color_map { [0 rgbt <1, 0, 0, 0.3>] [0.5 rgbf <0, 1, 0, 0.5>] [1 rgbt <0, 0, 1, 0.6>] }
}
rainbow { angle 30 width 10 distance 20 direction <0, 0, 1> color_map { [0 rgb <1, 1, 0>] [1 rgbt <1, 0, 1, 0.5>] } }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } }
sphere { <1, 1, 4>, 1 pigment { rgb <1, 0.4, 0.3> } }
