// expect: tests/bad_input/eval_t_camera_angle.pov:4:16: error: camera angle must be between 0 and 180 degrees
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { angle 200 }
sphere { z, 1 }
