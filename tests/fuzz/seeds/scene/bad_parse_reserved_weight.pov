#version 3.7;
#declare weight = 2;
