// expect: tests/bad_input/eval_macro_arguments.pov:4:1: error: macro 'Ball' takes 1 argument, found 2
#version 3.7;
#macro Ball(R) sphere { 0, R } #end
Ball(1, 2)
