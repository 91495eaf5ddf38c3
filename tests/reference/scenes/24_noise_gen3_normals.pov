// Normal patterns under noise_generator 3: bumps, dents, wrinkles, granite; and bozo with
// noise_generator 1 and 2 in the pigment overriding the global 3.
#version 3.7;
global_settings { assumed_gamma 1.0 noise_generator 3 }

camera { location <0, 0, -9> look_at <0, 0, 0> angle 50 }
light_source { <-5, 6, -8>, rgb 1 }
background { rgb 0.2 }
#declare Base = pigment { rgb <0.7, 0.75, 0.8> }
sphere { <-2.6, 1.3, 0>, 1.2 pigment { Base } normal { bumps 0.8 scale 0.25 } finish { phong 0.7 } }
sphere { <0, 1.3, 0>, 1.2 pigment { Base } normal { dents 0.8 scale 0.4 } finish { phong 0.7 } }
sphere { <2.6, 1.3, 0>, 1.2 pigment { Base } normal { wrinkles 0.8 scale 0.4 } finish { phong 0.7 } }
sphere { <-2.6, -1.3, 0>, 1.2 pigment { Base } normal { granite 0.5 scale 2 } finish { phong 0.7 } }
sphere { <0, -1.3, 0>, 1.2 pigment { bozo noise_generator 1 color_map { [0 rgb 0] [1 rgb 1] } scale 0.3 } }
sphere { <2.6, -1.3, 0>, 1.2 pigment { bozo noise_generator 2 color_map { [0 rgb 0] [1 rgb 1] } scale 0.3 } }
