// expect: tests/bad_input/limit_mesh_camera_rays.pov:6:24: error: mesh_camera: rays per pixel must be a whole number from 1 to 4096, found 1e+09
#version 3.7;
global_settings { assumed_gamma 1 }
#declare M = mesh { triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } }
// A billion rays per pixel (distribution 1 takes any count): refused, not looped over.
camera { mesh_camera { 1e9 1 mesh { M } } }
sphere { 0, 1 pigment { rgb 1 } }
