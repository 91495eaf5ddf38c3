// expect: PLACEHOLDER
// the header claims 10^12 faces in a 100-byte file (no allocation by the claim)
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
mesh { "data/mesh_huge_count.ply" }
