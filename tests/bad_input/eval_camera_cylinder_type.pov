// A cylinder camera of a type POV-Ray does not have.
// expect: tests/bad_input/eval_camera_cylinder_type.pov:5:19: error: camera 'cylinder' takes a type of 1, 2, 3 or 4
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { cylinder 7 location -5*z }
sphere { 0, 1 pigment { rgb 1 } }
