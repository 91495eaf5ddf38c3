// expect: tests/bad_input/cloud_ply_obj_info.pov:5:1: error: point_set: tests/bad_input/data/cloud_ply_obj_info.ply:4: obj_info num_cols and num_rows must both be given and multiply to the vertex count (12)
// obj_info num_cols x num_rows = 1e10 (PCL sizes the cloud by it)
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_ply_obj_info.ply" }
