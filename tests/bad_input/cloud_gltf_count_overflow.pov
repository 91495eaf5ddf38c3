// expect: tests/bad_input/cloud_gltf_count_overflow.pov:5:1: error: point_set: tests/bad_input/data/cloud_gltf_count_overflow.gltf: accessor 0 (POSITION): runs past the end of its buffer
// an accessor count whose byte size wraps past 2^64
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_gltf_count_overflow.gltf" }
