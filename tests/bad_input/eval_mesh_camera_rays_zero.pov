// expect: tests/bad_input/eval_mesh_camera_rays_zero.pov:6:24: error: mesh_camera: rays per pixel must be a whole number from 1 to 4096, found 0
#version 3.7;
global_settings { assumed_gamma 1 }
#declare M = mesh { triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } }
// No ray per pixel: POV-Ray refuses 0.
camera { mesh_camera { 0 0 mesh { M } } }
sphere { 0, 1 pigment { rgb 1 } }
