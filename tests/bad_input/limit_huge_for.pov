// expect: tests/bad_input/limit_huge_for.pov:3:1: error: #for loop exceeded 100000 iterations
#version 3.7;
#for (I, 1, 1e12)
#end
