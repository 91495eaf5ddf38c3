// expect: tests/bad_input/limit_number_of_waves.pov:4:35: error: number_of_waves must be at most 1000
#version 3.7;
global_settings { assumed_gamma 1 }
global_settings { number_of_waves 1e9 }
plane { y, 0 pigment { waves } }
