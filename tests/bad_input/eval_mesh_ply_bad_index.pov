// expect: PLACEHOLDER
// a face indexes vertex 7 of 3
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
mesh { "data/mesh_bad_index.ply" }
