// expect: tests/bad_input/eval_ovus_nan.pov:3:1: error: ovus: radii must be finite, got nan and 1
#version 3.7;
ovus { sqrt(-1), 1 }
