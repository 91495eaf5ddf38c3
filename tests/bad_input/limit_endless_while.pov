// expect: tests/bad_input/limit_endless_while.pov:3:1: error: #while loop exceeded 100000 iterations
#version 3.7;
#while (1)
#end
