#version 3.7;
#declare A = sphere { 0, 1 }
#for (I, 1, 40)
  #declare A = union { object { A } object { A } }
#end
object { A }
