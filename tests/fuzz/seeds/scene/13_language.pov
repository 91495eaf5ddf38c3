// The scene language: #declare'd objects, pigments and finishes reused via object { Name },
// a #while loop placing spheres on a spiral, #if / #else, #local, float and vector
// functions (sin cos sqrt pow abs min max radians vlength vnormalize vcross vdot).
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.8, 0.9, 1> }

#declare CamPos = <0, 4.5, -7>;
camera { location CamPos look_at <0, 0.4, 0> }
light_source { vnormalize(<-1, 2, -1>) * 12, rgb 1 }
background { rgb <0.12, 0.1, 0.15> }

#declare Shiny = finish { ambient 0.2 diffuse 0.65 phong 0.6 phong_size 40 }
#declare Warm = pigment { rgb <1, 0.5, 0.2> }
#declare Cool = pigment { rgb <0.2, 0.5, 1> }
#declare Ball = sphere { <0, 0, 0>, 0.3 finish { Shiny } }

#declare N = 14;
#declare I = 0;
#declare Odd = 0;
#while (I < N)
  #local A = radians(I * 360 / 10);
  #local Rad = 1 + 0.12 * I;
  #local P = <Rad * cos(A), 0.3 + 0.08 * I, Rad * sin(A)>;
  object { Ball
    #if (Odd = 0)
      pigment { Warm }
    #else
      pigment { Cool }
    #end
    scale 0.6 + 0.4 * abs(sin(A))
    translate P }
  #declare I = I + 1;
  #declare Odd = 1 - Odd;
#end

// a pillar whose dimensions come from vector functions
#declare Axis = vcross(x, z);           // = -y
#declare H = vlength(<3, 4, 0>) / 2.5;  // = 2
#declare W = sqrt(pow(0.3, 2) + pow(0.4, 2)); // = 0.5
cylinder { <0, 0, 0>, -Axis * H, min(W, 0.45) pigment { rgb <0.9, 0.9, 0.9> } finish { Shiny } }
#if (vdot(x, y) = 0)
  #if (max(1, 2) = 2)
    sphere { <0, H + 0.4, 0>, 0.4 pigment { rgb <1, 1, 0.3> } }
  #end
#else
  sphere { <0, H + 0.4, 0>, 0.4 pigment { rgb <1, 0, 1> } }
#end
plane { y, 0 pigment { checker rgb <0.6, 0.6, 0.6> rgb <0.35, 0.35, 0.35> } }
