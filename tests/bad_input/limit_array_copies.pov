// expect: tests/bad_input/limit_array_copies.pov:8:12: error: scene made or copied more than 50000000 array elements in total
// (each copy of a 4-million-element array costs as much as 4 million loop iterations)
// (the 50 million element copies take 6-13 s on a loaded 2-core machine, hence the bound)
// seconds: 60
#version 3.7;
#declare A = array[4000000];
#for (I, 1, 1000)
  #declare B = A;
#end
