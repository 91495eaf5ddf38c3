// noise_generator 3 with turbulence: marble's and agate's scalar turbulence use the generator,
// the vector turbulence (warp turbulence, bozo's classic turbulence) is the same for every
// generator (measured: tools/measure_noise). Lit spheres, bumps normal under generator 3.
#version 3.7;
global_settings { assumed_gamma 1.0 noise_generator 3 }

camera { location <0, 0, -9> look_at <0, 0, 0> angle 50 }
light_source { <-5, 6, -8>, rgb 1 }
background { rgb 0.2 }
#declare Map = color_map { [0 rgb <0.1, 0.05, 0.02>] [0.6 rgb <0.8, 0.6, 0.4>] [1 rgb 1] }
sphere { <-2.6, 1.3, 0>, 1.2 pigment { marble turbulence 0.8 color_map { Map } scale 0.7 } }
sphere { <0, 1.3, 0>, 1.2 pigment { agate color_map { Map } scale 0.6 } }
sphere { <2.6, 1.3, 0>, 1.2 pigment { bozo turbulence 0.6 octaves 4 color_map { Map } scale 0.5 } }
sphere { <-2.6, -1.3, 0>, 1.2 pigment { gradient y warp { turbulence 0.4 } color_map { Map } scale 0.8 } }
sphere { <0, -1.3, 0>, 1.2 pigment { granite turbulence 0.3 lambda 3 omega 0.6 color_map { Map } } }
sphere { <2.6, -1.3, 0>, 1.2 pigment { rgb <0.8, 0.7, 0.5> } normal { bumps 0.6 scale 0.3 } finish { phong 0.6 } }
