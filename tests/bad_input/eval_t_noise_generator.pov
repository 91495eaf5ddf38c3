// expect: tests/bad_input/eval_t_noise_generator.pov:4:46: error: noise_generator must be 1, 2 or 3
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { bozo noise_generator 4 } }
