// expect: tests/bad_input/cloud_gltf_deep.pov:5:1: error: point_set: tests/bad_input/data/cloud_gltf_deep.gltf: glTF JSON nested deeper than 256 levels
// extras nested 2000 deep (tinygltf converts them recursively: 20000 overflow its stack)
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_gltf_deep.gltf" }
