// Finish highlights: phong / phong_size, specular / roughness, brilliance, metallic,
// highlights on a partly transparent sphere (not scaled by 1 - filter - transmit).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0.5, -7> look_at <0, 0.3, 0> }
light_source { <-6, 7, -8>, rgb 1 }
light_source { <6, 2, -5>, rgb <0.4, 0.4, 0.5> }
background { rgb 0.05 }

#declare R = 0.75;
// top row: phong sizes
sphere { <-2.4, 1.2, 0>, R pigment { rgb <0.8, 0.1, 0.1> } finish { phong 0.9 phong_size 10 } }
sphere { <-0.8, 1.2, 0>, R pigment { rgb <0.8, 0.1, 0.1> } finish { phong 0.9 phong_size 60 } }
sphere { < 0.8, 1.2, 0>, R pigment { rgb <0.8, 0.1, 0.1> } finish { specular 0.8 roughness 0.1 } }
sphere { < 2.4, 1.2, 0>, R pigment { rgb <0.8, 0.1, 0.1> } finish { specular 0.8 roughness 0.01 } }
// bottom row: brilliance, metallic, transparent with phong
sphere { <-2.4, -0.6, 0>, R pigment { rgb <0.2, 0.8, 0.3> } finish { brilliance 4 diffuse 0.9 } }
sphere { <-0.8, -0.6, 0>, R pigment { rgb <0.9, 0.7, 0.1> } finish { phong 0.8 phong_size 20 metallic } }
sphere { < 0.8, -0.6, 0>, R pigment { rgb <0.9, 0.7, 0.1> } finish { specular 0.7 roughness 0.03 metallic 0.5 ambient 0.05 diffuse 0.5 } }
sphere { < 2.4, -0.6, 0>, R pigment { rgbt <0.2, 0.3, 1, 0.7> } finish { phong 1 phong_size 80 } }
plane { -z, -1.5 pigment { rgb <0.5, 0.5, 0.45> } }
