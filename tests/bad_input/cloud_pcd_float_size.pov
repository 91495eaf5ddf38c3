// expect: tests/bad_input/cloud_pcd_float_size.pov:5:1: error: point_set: tests/bad_input/data/cloud_pcd_float_size.pcd:5: field 'z' has TYPE F and SIZE 1 (a float is 4 or 8 bytes)
// TYPE F with SIZE 1 (PCL reads past the point's fields)
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_pcd_float_size.pcd" }
