// expect: tests/bad_input/eval_mesh_obj_bad_index.pov:5:8: error: mesh: tests/bad_input/data/mesh_bad_index.obj: face 0: vertex index 8 out of range (3 vertices)
// an OBJ face names vertex 9 of 3
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
mesh { "data/mesh_bad_index.obj" }
