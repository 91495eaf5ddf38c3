// expect: tests/bad_input/eval_array_redeclared_in_subscript.pov:6:10: error: 'A' is a float, not an array
// (the subscript's macro replaces the array before the element is stored: an error, not a dangling array)
#version 3.7;
#declare A = array[3];
#macro Shrink() #declare A = 0; 1 #end
#declare A[Shrink()] = 5;
