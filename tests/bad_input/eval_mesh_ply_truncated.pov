// expect: tests/bad_input/eval_mesh_ply_truncated.pov:5:8: error: mesh: tests/bad_input/data/mesh_truncated.ply: truncated file: it ends in face 1
// a binary PLY whose second face stops after two of its three indices
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
mesh { "data/mesh_truncated.ply" }
