// expect: tests/bad_input/cloud_ply_no_properties.pov:5:1: error: point_set: tests/bad_input/data/cloud_ply_no_properties.ply:3: element 'vertex' has no properties
// 4e9 vertices with no properties in 73 bytes (PCL spins through them)
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_ply_no_properties.ply" }
