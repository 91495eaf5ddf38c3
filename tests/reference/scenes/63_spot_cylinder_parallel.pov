// Spotlights (radius, falloff, tightness, point_at; one with negative radius), a cylinder
// light and a parallel light with fading, and a looks_like shape at a light.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 6, -9> look_at <0, 0, 0> angle 60 }
light_source { <-3, 5, -2> rgb <1, 0.8, 0.6> spotlight point_at <-2, 0, 1> radius 12 falloff 25 tightness 10 }
light_source { <3, 6, 0> rgb <0.6, 0.8, 1> spotlight point_at <2.5, 0, 1> radius 20 falloff 20 }
light_source { <0, 4, -4> rgb 0.7 spotlight point_at <0, 0, -1> radius -5 falloff 40 tightness 3 }
light_source { <0, 1, -8> rgb <1, 0.2, 0.2> cylinder point_at <0, 0.2, 4> radius 0.3 falloff 0.6 tightness 2 }
light_source { <6, 8, -3> rgb <0.3, 0.3, 0.2> parallel point_at <0, 0, 0> fade_distance 8 fade_power 1 }
light_source { <-4, 3, 3> rgb <0.3, 0.2, 0.4> looks_like { sphere { 0, 0.3 pigment { rgb 1 } finish { ambient 1 diffuse 0 } } } }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <-2, 0.6, 1>, 0.6 pigment { rgb 1 } finish { phong 0.8 } }
box { <2, 0, 0.5>, <3, 1.5, 1.5> pigment { rgb <1, 1, 0.5> } }
cylinder { <0, 0, 2>, <0, 1.5, 2>, 0.4 pigment { rgb 1 } }
