// expect: tests/bad_input/cloud_gltf_instancing.pov:5:1: error: point_set: tests/bad_input/data/cloud_gltf_instancing.gltf: more than 1000000 node instances (instanced too often?)
// nodes instancing each other ten times per level: 10^9 copies from 700 bytes
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_gltf_instancing.gltf" }
