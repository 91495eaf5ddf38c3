// A negative light darkens what it lights (POV-Ray applies it like any other light).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0.3, 0> }
light_source { <0, 4, -10>, rgb 1 }
light_source { <6, 5, -8>, rgb <-0.5, -0.3, -0.1> }
plane { y, -1.5 pigment { rgb <0.8, 0.8, 0.7> } }
sphere { <0, 0, 0>, 1.3 pigment { rgb 1 } finish { phong 0.4 } }
