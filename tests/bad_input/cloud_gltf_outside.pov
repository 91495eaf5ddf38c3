// expect: tests/bad_input/cloud_gltf_outside.pov:5:1: error: point_set: tests/bad_input/data/cloud_gltf_outside.gltf: cannot read glTF: File not found : ../cloud_ply_nan.pov
// a buffer uri leaving the glTF's folder
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_gltf_outside.gltf" }
