// expect: tests/bad_input/eval_mesh_unknown_type.pov:5:8: error: mesh: tests/bad_input/data/mesh_unknown.stl: unknown mesh file type '.stl' (use .ply, .obj, .gltf or .glb)
// a mesh file type pssray does not read
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
mesh { "data/mesh_unknown.stl" }
