// expect: tests/bad_input/cloud_ply_empty_faces.pov:5:1: error: point_set: tests/bad_input/data/cloud_ply_empty_faces.ply:7: element 'face' has no properties
// 3e9 faces without properties after the vertices
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_ply_empty_faces.ply" }
