// expect: tests/bad_input/eval_ovus_negative.pov:3:1: error: ovus: both radii must be positive, got 1 and -0.5
#version 3.7;
ovus { 1, -0.5 }
