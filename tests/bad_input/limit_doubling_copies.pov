// expect: tests/bad_input/limit_doubling_copies.pov:5:37: error: 'union' would hold more than 1000000 objects (primitives, CSG and lights, each copy counted)
#version 3.7;
#declare A = sphere { 0, 1 }
#for (I, 1, 40)
  #declare A = union { object { A } object { A } }
#end
object { A }
