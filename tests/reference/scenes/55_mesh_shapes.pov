// triangle, smooth_triangle, mesh (per-triangle textures), mesh2 (texture_list, uv_vectors
// with uv_mapping, normal_vectors), a closed mesh2 cube cut by a sphere (difference: the cut
// face shows) and intersected with a box, polygon with a hole and two sub-polygons.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -10> look_at <0, 0.5, 0> angle 55 }
light_source { <-6, 12, -10>, rgb 1 }
background { rgb <0.25, 0.3, 0.45> }
plane { y, -1.5 pigment { checker rgb 0.8, rgb 0.5 } }

triangle { <-5.5, -1, 0>, <-3.5, -1, 0.5>, <-4.5, 1, 0> pigment { rgb <1, 0.3, 0.2> } }
smooth_triangle { <-3.2, -1, 0>, <-0.5, 0, -1>, <-1.2, -1, 0>, <0.5, 0, -1>, <-2.2, 1.2, 0.3>, <0, 1, -0.5>
  pigment { rgb <0.3, 1, 0.4> } finish { phong 0.8 phong_size 20 } }

#declare Red = texture { pigment { rgb <1, 0.2, 0.2> } }
#declare Blue = texture { pigment { rgb <0.2, 0.3, 1> } }
mesh {
  triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> texture { Red } }
  triangle { <1, 0, 0>, <1, 1, 0>, <0, 1, 0> texture { Blue } }
  triangle { <0, 1, 0>, <1, 1, 0>, <0.5, 1.6, -0.3> }
  pigment { rgb <1, 1, 0.2> }
  rotate y*-20 translate <-0.4, -1, -1>
}

// A closed cube as mesh2: 8 vertices, 12 faces, two textures.
#declare Cube = mesh2 {
  vertex_vectors { 8, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0>, <0,0,1>, <1,0,1>, <1,1,1>, <0,1,1> }
  texture_list { 2, texture { pigment { rgb <0.9, 0.6, 0.2> } }, texture { pigment { rgb <0.5, 0.2, 0.8> } } }
  face_indices { 12,
    <0,1,2>, 0, <0,2,3>, 0,  <4,6,5>, 0, <4,7,6>, 0,
    <0,4,5>, 1, <0,5,1>, 1,  <3,2,6>, 1, <3,6,7>, 1,
    <0,3,7>, 0, <0,7,4>, 0,  <1,5,6>, 1, <1,6,2>, 1 }
  inside_vector <0.3, 0.6, 0.7>
}
difference {
  object { Cube scale 1.6 translate -0.8 }
  sphere { <-0.8, 0.8, -0.8>, 0.9 pigment { rgb <0.3, 0.9, 0.9> } }
  rotate y*30 translate <2.2, 0, 0>
}
intersection {
  object { Cube scale 1.2 translate -0.6 }
  sphere { 0, 0.78 pigment { rgb 1 } }
  rotate <20, 40, 0> translate <1.8, 2.4, 1>
}

// uv_vectors with uv_mapping, normal_vectors (a curved-looking square).
mesh2 {
  vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> }
  normal_vectors { 4, <-0.5,-0.5,-1>, <0.5,-0.5,-1>, <0.5,0.5,-1>, <-0.5,0.5,-1> }
  uv_vectors { 4, <0,0>, <1,0>, <1,1>, <0,1> }
  face_indices { 2, <0,1,2>, <0,2,3> }
  pigment { uv_mapping checker rgb 0.1, rgb 1 scale 0.25 }
  finish { ambient 0.3 diffuse 0.7 }
  scale 1.8 translate <3.6, -1, -1.5>
}

// polygon: an outer square with a square hole, then a triangle (three sub-polygons).
polygon { 14,
  <0, 0>, <2, 0>, <2, 2>, <0, 2>, <0, 0>,
  <0.5, 0.5>, <1.5, 0.5>, <1.5, 1.5>, <0.5, 1.5>, <0.5, 0.5>,
  <2.5, 0>, <3.5, 0>, <3, 1.5>, <2.5, 0>
  pigment { rgb <1, 0.5, 0.8> }
  rotate x*-10 translate <-5, 1.5, 2>
}
