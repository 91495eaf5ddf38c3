// Layered textures: a semi-transparent checker (filter and transmit squares) over a red
// layer; each layer's own finish (highlights, reflection) and normal; a clear layer over a
// glass-like bottom whose refraction sees the product of the layers' filters.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 0.9, 0> }
light_source { <-4, 8, -5>, rgb 1 }
background { rgb <0.3, 0.4, 0.6> }

plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } }
sphere { <-2.2, 1, 0>, 1
  texture { pigment { rgb <0.9, 0.1, 0.1> } finish { phong 0.9 phong_size 80 } }
  texture { pigment { checker rgbf <1, 1, 0.2, 0.6> rgbt <0.1, 0.3, 1, 0.5> scale 0.4 } finish { diffuse 0.7 } } }
sphere { <0, 1, 0.5>, 1
  texture { pigment { rgb <0.2, 0.6, 0.2> } normal { gradient y 0.8 scale 0.2 } finish { reflection 0.3 } }
  texture { pigment { checker rgbt <1, 1, 1, 1> rgbf <0.9, 0.5, 0.1, 0.3> scale 0.5 } finish { specular 0.7 } } }
sphere { <2.2, 1, 0>, 1
  texture { pigment { rgbf <0.8, 0.9, 1, 0.9> } finish { phong 0.5 } }
  texture { pigment { checker rgbt <1, 0.3, 0.3, 0.8> rgbf <0.3, 1, 0.3, 0.8> scale 0.35 } finish { ambient 0 diffuse 0.3 } }
  interior { ior 1.4 } }
box { <-1.4, 0, -2.6>, <-0.4, 0.8, -1.6>
  texture { pigment { rgb <0.9, 0.8, 0.2> } }
  texture { pigment { rgbt <0.2, 0.2, 0.9, 0.5> } finish { phong 1 } }
  texture { pigment { checker rgbt <1, 1, 1, 1> rgb <0.9, 0.9, 0.9> scale 0.2 } } }
