// expect: tests/bad_input/eval_t_macro_argument_count.pov:5:1: error: macro 'Ball' takes 2 arguments, found 1
#version 3.7;
global_settings { assumed_gamma 1.0 }
#macro Ball(P, R) sphere { P, R } #end
Ball(0)
