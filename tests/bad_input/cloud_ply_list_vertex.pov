// expect: tests/bad_input/cloud_ply_list_vertex.pov:5:1: error: point_set: tests/bad_input/data/cloud_ply_list_vertex.ply:4: list property 'x' in the vertex element is not supported
// a list property in the vertex element (PCL asserts on it)
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_ply_list_vertex.ply" }
