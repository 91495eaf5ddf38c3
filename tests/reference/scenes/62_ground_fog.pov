// Ground fog (fog_type 2) with fog_offset and fog_alt along a tilted up vector, with
// turbulence; a constant fog with turbulence over it; a hollow and a solid transparent
// sphere (fog is not seen inside non-hollow objects).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -8> look_at <0, 1, 0> angle 65 }
light_source { <-5, 10, -5> rgb 1.2 }
background { rgb <0.3, 0.5, 0.9> }
fog {
  fog_type 2 distance 3 color rgbf <0.9, 0.9, 1, 0.2>
  fog_offset 0.5 fog_alt 1.2 up <0.1, 1, 0> rotate z * 5
  turbulence 0.6 turb_depth 0.4 octaves 4 omega 0.6 lambda 2.5
}
fog { distance 60 color rgbt <0.5, 0.3, 0.1, 0.2> turbulence <0.3, 0.2, 0.5> }
plane { y, 0 pigment { checker rgb <0.8, 0.6, 0.4> rgb <0.3, 0.4, 0.2> scale 2 } }
sphere { <-2, 1.5, 4>, 1.5 pigment { rgbt <1, 1, 1, 0.8> } hollow }
sphere { <2.2, 1.5, 4>, 1.5 pigment { rgbt <1, 1, 1, 0.8> } }
box { <-1, 0, 20>, <1, 6, 21> pigment { rgb <1, 0.2, 0.2> } }
