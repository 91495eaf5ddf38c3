// expect: tests/bad_input/eval_max_trace_level.pov:3:51: error: max_trace_level must be between 1 and 256
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 1e6 }
