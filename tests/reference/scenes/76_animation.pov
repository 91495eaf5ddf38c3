// Animation, rendered as frames 1 to 3 (+KFI1 +KFF3: clock 0, 0.5, 1): a ball rolling along
// x by clock, a box turning by frame_number, colours from clock_delta, final_frame and
// clock_on, so any wrong clock value moves or recolours something.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <-5, 8, -6>, color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> * (clock_on ? 1 : 0.2) }

sphere { <-2 + 4 * clock, 0.6, 0>, 0.6
  pigment { rgb <1, clock, 0.2> } }
box { -0.5, 0.5
  rotate y * 30 * frame_number
  translate <0, 0.5, 1.5>
  pigment { rgb <clock_delta, frame_number / final_frame, 1 - clock> } }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.5 translate x * initial_clock + z * (final_clock - 1) } }
