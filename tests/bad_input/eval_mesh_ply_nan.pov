// expect: tests/bad_input/eval_mesh_ply_nan.pov:5:8: error: mesh: tests/bad_input/data/mesh_nan.ply: vertex 1 is not finite: <nan, 0, 0>
// a vertex with x = NaN
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
mesh { "data/mesh_nan.ply" }
