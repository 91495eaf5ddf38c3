// Every primitive side by side: sphere, box, cylinder (closed and open), cone (closed and
// open, with a non-zero tip radius), torus, disc (with hole), plane.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 4, -7.3> look_at <0, 0.3, 0> angle 60 }
light_source { <-4, 9, -5>, rgb 1 }
light_source { <6, 5, -3>, rgb 0.4 }
background { rgb <0.1, 0.1, 0.15> }

#declare F = finish { ambient 0.15 diffuse 0.7 phong 0.3 phong_size 30 }

sphere { <-3, 0.8, 1.5>, 0.8 pigment { rgb <1, 0.2, 0.2> } finish { F } }
box { <-0.7, 0, 0.8>, <0.7, 1.2, 2.2> rotate <0, 25, 0> pigment { rgb <0.2, 1, 0.2> } finish { F } }
cylinder { <3, 0, 1.5>, <3, 1.6, 1.5>, 0.6 pigment { rgb <0.2, 0.4, 1> } finish { F } }
cylinder { <-3.1, 0.2, -1.2>, <-1.9, 1.3, -1.4>, 0.4 open pigment { rgb <1, 1, 0.2> } finish { F } }
cone { <-0.6, 0, -1.3>, 0.7, <-0.4, 1.5, -1.1>, 0.15 pigment { rgb <1, 0.5, 0.1> } finish { F } }
cone { <0.8, 1.3, -1.6>, 0.5, <1.2, 0.1, -1.6>, 0.1 open pigment { rgb <0.3, 1, 1> } finish { F } }
torus { 0.6, 0.2 rotate <-30, 0, 20> translate <2.8, 0.8, -1.3> pigment { rgb <1, 0.3, 1> } finish { F } }
disc { <0, 0.01, -3>, <0.3, 1, -0.4>, 1.1, 0.4 pigment { rgb <0.9, 0.9, 0.9> } finish { F } }
plane { y, 0 pigment { rgb <0.5, 0.45, 0.4> } }
