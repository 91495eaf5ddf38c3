// spiral2: the pigment with its default triangle wave (3 and 5 arms), a ramp wave moved along
// z, and spiral2 as a normal (the slope of the same values), lit.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -10> look_at 0 angle 45 }
light_source { <-10, 15, -15>, rgb 1 }
background { rgb <0.2, 0.3, 0.5> }

#declare Flat = finish { ambient 1 diffuse 0 };
box { <-1.8, -1.8, 0>, <1.8, 1.8, 0.1>
  pigment { spiral2 3 color_map { [0 rgb 0] [1 rgb <1, 0.8, 0.3>] } scale 0.6 }
  finish { Flat } translate <-2, 2, 0> }
box { <-1.8, -1.8, 0>, <1.8, 1.8, 0.1>
  pigment { spiral2 5 ramp_wave color_map { [0 rgb <0, 0.2, 0.4>] [1 rgb 1] } translate z*0.35 scale 0.8 }
  finish { Flat } translate <2, 2, 0> }
box { <-1.8, -1.8, 0>, <1.8, 1.8, 0.1>
  pigment { spiral2 2 color_map { [0 rgb 0] [0.5 rgb <0.2, 1, 0.4>] [1 rgb 1] } rotate z*20 scale 0.5 }
  finish { Flat } translate <-2, -2, 0> }
box { <-1.8, -1.8, 0>, <1.8, 1.8, 0.1>
  pigment { rgb 0.9 } normal { spiral2 4, 0.8 scale 0.7 }
  finish { ambient 0.2 diffuse 0.8 } translate <2, -2, 0> }
