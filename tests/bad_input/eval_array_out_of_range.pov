// expect: tests/bad_input/eval_array_out_of_range.pov:5:21: error: array subscript 3 out of range: dimension 2 of 'A' has size 3 (subscripts 0 to 2)
#version 3.7;
#declare A = array[2][3] { {1, 2, 3}, {4, 5, 6} }
#for (I, 0, 3)
  #declare X = A[1][I];
#end
