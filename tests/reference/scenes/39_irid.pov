// irid { amount thickness }: thin-film interference on spheres lit from two sides, with
// diffuse, phong and specular; amounts 0.25 to 1, thicknesses 0.1 to 1 (no turbulence: that
// uses noise).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
light_source { <-5, 5, -10>, rgb 1 }
light_source { <8, -2, -6>, rgb <0.5, 0.6, 0.7> }
background { rgb <0.1, 0.1, 0.15> }

#declare Row = 0;
#while (Row < 2)
  #declare Col = 0;
  #while (Col < 4)
    sphere { <-3 + 2 * Col, 1.5 - 3 * Row, 0>, 0.95
      pigment { rgb <0.7, 0.7, 0.75> }
      finish { ambient 0.05 diffuse 0.7 phong 0.6 specular 0.3 roughness 0.02
               irid { 0.25 + 0.25 * Col thickness 0.1 + 0.3 * Col + 0.5 * Row } } }
    #declare Col = Col + 1;
  #end
  #declare Row = Row + 1;
#end
