// expect: PLACEHOLDER
// an OBJ face names vertex 9 of 3
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
mesh { "data/mesh_bad_index.obj" }
