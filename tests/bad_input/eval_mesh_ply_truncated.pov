// expect: PLACEHOLDER
// a binary PLY whose second face stops after two of its three indices
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
mesh { "data/mesh_truncated.ply" }
