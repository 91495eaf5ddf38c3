#version 3.7;
#macro Ball(R) sphere { 0, R } #end
Ball(1, 2)
