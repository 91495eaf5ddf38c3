#version 3.7;
#for (I, 1, 1e12)
#end
