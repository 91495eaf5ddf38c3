#version 3.7;
#declare Name = "no end quote;
sphere { 0, 1 }
