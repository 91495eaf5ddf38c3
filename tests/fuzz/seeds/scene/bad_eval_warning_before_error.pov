#version 3.7;
global_settings { assumed_gamma 1 }
#declare R = 1/0;
sphere { 0, R }
