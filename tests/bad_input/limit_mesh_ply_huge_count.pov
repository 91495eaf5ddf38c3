// expect: tests/bad_input/limit_mesh_ply_huge_count.pov:5:8: error: mesh: tests/bad_input/data/mesh_huge_count.ply: truncated file: header declares 1000000000000 'face' elements, file has at most 13
// the header claims 10^12 faces in a 100-byte file (no allocation by the claim)
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
mesh { "data/mesh_huge_count.ply" }
