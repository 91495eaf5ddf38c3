// expect: tests/bad_input/eval_t_endless_while.pov:5:1: error: #while loop exceeded 100000 iterations
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare I = 0;
#while (I < 1)
#end
