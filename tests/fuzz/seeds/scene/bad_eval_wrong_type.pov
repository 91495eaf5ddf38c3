#version 3.7;
#declare P = pigment { rgb 1 }
sphere { P, 1 }
