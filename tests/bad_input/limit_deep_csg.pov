// expect: tests/bad_input/limit_deep_csg.pov:5:16: error: CSG nested deeper than 256 levels (to collect objects in a loop, put the loop inside one union)
#version 3.7;
#declare A = sphere { 0, 1 }
#for (I, 1, 10000)
  #declare A = union { object { A } sphere { I * x, 1 } }
#end
object { A }
