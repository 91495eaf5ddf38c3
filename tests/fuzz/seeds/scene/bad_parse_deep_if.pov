#version 3.7;
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#if (1)
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
#end
