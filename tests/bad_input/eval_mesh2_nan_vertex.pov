// expect: tests/bad_input/eval_mesh2_nan_vertex.pov:6:9: error: 'vertex_vectors' entry must be finite
// a NaN vertex in vertex_vectors
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
#declare Nan = sqrt(-1);
mesh2 { vertex_vectors { 3, <0, 0, 0>, <Nan, 0, 0>, <0, 1, 0> } face_indices { 1, <0, 1, 2> } }
