// expect: tests/bad_input/limit_huge_array.pov:4:14: error: this array would have more than 4000000 elements
// (POV-Ray allocates it; here a bound keeps a scene from taking gigabytes.)
#version 3.7;
#declare A = array[100000][100000];
