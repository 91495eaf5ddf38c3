// expect: tests/bad_input/eval_t_max_trace_level_absurd.pov:4:35: error: max_trace_level must be between 1 and 256
#version 3.7;
global_settings { assumed_gamma 1.0 }
global_settings { max_trace_level 1000000 }
sphere { 0, 1 }
