// expect: tests/bad_input/cloud_gltf_chunk_lie.pov:5:1: error: point_set: tests/bad_input/data/cloud_gltf_chunk_lie.glb: GLB JSON chunk of 1000000 bytes, file has 27 after the header
// a GLB whose JSON chunk claims 1 MB in a 47-byte file
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_gltf_chunk_lie.glb" }
