// The object pattern: colours outside / inside an object given by identifier (a CSG), an
// object written in place and moved with the pattern, the default entries (blue outside,
// green inside), pigment entries, and the pattern in a texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -10> look_at 0 angle 45 }
light_source { <-10, 15, -15>, rgb 1 }
background { rgb <0.2, 0.3, 0.5> }

#declare Flat = finish { ambient 1 diffuse 0 };
#declare Ring = difference { cylinder { -z, z, 1.5 } cylinder { -2*z, 2*z, 0.8 } };
box { <-1.8, -1.8, 0>, <1.8, 1.8, 0.1>
  pigment { object { Ring rgb <0.1, 0.1, 0.3>, rgb <1, 0.8, 0.2> } }
  finish { Flat } translate <-2, 2, 0> }
box { <-1.8, -1.8, 0>, <1.8, 1.8, 0.1>
  pigment { object { box { -1, 1 rotate z*30 } } scale <1.4, 0.8, 1> }
  finish { Flat } translate <2, 2, 0> }
box { <-1.8, -1.8, 0>, <1.8, 1.8, 0.1>
  pigment { object { sphere { 0, 1.2 } pigment { checker rgb 1, rgb 0 scale 0.3 }, pigment { gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } } }
  finish { Flat } translate <-2, -2, 0> }
sphere { 0, 1.7
  texture { object { box { <-2, -0.5, -2>, <2, 0.5, 2> } texture { pigment { rgb 0.8 } finish { phong 1 } },
                     texture { pigment { rgb <0.9, 0.2, 0.1> } finish { ambient 0.3 } } } rotate z*-30 }
  translate <2, -2, 0> }
