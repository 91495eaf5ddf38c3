// expect: tests/bad_input/limit_mesh_gltf_count_lie.pov:5:8: error: mesh: tests/bad_input/data/mesh_gltf_count_lie.gltf: accessor 1 (indices): claims 4000000000 elements (at most 150000000)
// a glTF index accessor claims 4e9 indices in a 6-byte view
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
mesh { "data/mesh_gltf_count_lie.gltf" }
