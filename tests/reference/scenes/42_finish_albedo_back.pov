// Finish terms: diffuse, phong and specular albedo (with brilliance, phong_size,
// roughness), diffuse backside illumination of thin discs lit from behind, conserve_energy
// on transparent reflecting discs.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -8> look_at <0, 1, 0> }
light_source { <-3, 6, -6>, rgb 0.9 }
light_source { <2, 3, 8>, rgb <0.7, 0.6, 0.5> }
background { rgb <0.2, 0.25, 0.3> }

plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } }
sphere { <-3, 0.7, 0>, 0.7 pigment { rgb <0.8, 0.3, 0.2> } finish { diffuse albedo 0.5 brilliance 3 } }
sphere { <-1.5, 0.7, 0>, 0.7 pigment { rgb <0.2, 0.6, 0.3> } finish { diffuse 0.5 phong albedo 0.3 phong_size 12 } }
sphere { <0, 0.7, 0>, 0.7 pigment { rgb <0.2, 0.3, 0.8> } finish { diffuse 0.5 specular albedo 0.4 roughness 0.1 } }
disc { <1.6, 1.2, 0>, <0, 0, -1>, 0.7 pigment { rgb <0.9, 0.8, 0.3> } finish { diffuse 0.6, 0.4 } }
disc { <3.2, 1.2, 0>, <0.3, 0, -1>, 0.7 pigment { rgb <0.3, 0.8, 0.9> } finish { diffuse 0.3, 0.6 brilliance 2 } }
// conserve_energy on thin transparent reflecting discs (single surfaces), against one without
disc { <-1.6, 0.6, -2.2>, <0, 0.2, -1>, 0.55
  pigment { rgbt <0.9, 0.5, 0.2, 0.7> }
  finish { reflection { 0.1, 0.9 fresnel } conserve_energy } interior { ior 1.5 } }
disc { <0.4, 0.6, -2.2>, <0, 0.2, -1>, 0.55
  pigment { rgbf <0.3, 0.6, 1, 0.8> }
  finish { reflection { 0.2, 0.6 } conserve_energy } }
disc { <2.2, 0.6, -2.2>, <0, 0.2, -1>, 0.55
  pigment { rgbf <0.3, 0.6, 1, 0.8> }
  finish { reflection { 0.2, 0.6 } } }
