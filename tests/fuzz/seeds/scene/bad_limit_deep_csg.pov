#version 3.7;
#declare A = sphere { 0, 1 }
#for (I, 1, 10000)
  #declare A = union { object { A } sphere { I * x, 1 } }
#end
object { A }
