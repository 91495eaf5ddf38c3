// A few hundred objects made by loops: reflective spheres and boxes on a checker floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 9, -18> look_at <0, 0, 0> angle 50 }
light_source { <10, 20, -15>, rgb 1 }
light_source { <-12, 10, -6>, rgb 0.3 shadowless }
background { rgb <0.5, 0.62, 0.8> }
plane { y, -0.5 pigment { checker rgb 1, rgb 0.3 } }
#declare I = 0;
#while (I < 20)
  #declare J = 0;
  #while (J < 20)
    #if (mod(I + J, 2) = 0)
      sphere { <I - 9.5, 0, J - 9.5>, 0.42
        pigment { rgb <0.3 + I / 30, 0.4, 0.9 - J / 30> } finish { phong 0.5 reflection 0.2 } }
    #else
      box { <-0.35, -0.5, -0.35>, <0.35, 0.2, 0.35> translate <I - 9.5, 0, J - 9.5>
        pigment { rgb <0.9, 0.6 + J / 50, 0.3> } finish { specular 0.4 } }
    #end
    #declare J = J + 1;
  #end
  #declare I = I + 1;
#end
