// woods.inc's layered wood textures (two turbulent wood layers each) on lit boxes, as the
// incdemo/woods scenes use them, seen at a slant.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "woods.inc"

camera { location <0, 3, -9> look_at <0, 0, 0> angle 45 }
light_source { <-5, 10, -8>, rgb 1 }
background { rgb 0.3 }
#macro Block(T, X, Z)
  box { <-1, -0.3, -1>, <1, 0.3, 1> texture { T } translate <X, 0, Z> }
#end
Block(T_Wood1, -2.4, 1.2)
Block(T_Wood5, 0, 1.2)
Block(T_Wood9, 2.4, 1.2)
Block(T_Wood14, -2.4, -1.2)
Block(T_Wood19, 0, -1.2)
Block(T_Wood23, 2.4, -1.2)
