// expect: tests/bad_input/limit_mesh2_huge_count.pov:5:26: error: 'vertex_vectors' count must be a whole number from 0 to 50000000, got 1000000000000
// mesh2 claims 10^12 vertices and gives one: refused before anything is sized by the claim
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
mesh2 { vertex_vectors { 1e12, <0, 0, 0> } face_indices { 1, <0, 0, 0> } }
