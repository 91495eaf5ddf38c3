// expect: tests/bad_input/eval_t_rgb_two_components.pov:4:29: error: 'rgb' needs a 3-component vector
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { rgb <1, 2> } }
