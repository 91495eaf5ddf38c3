// expect: tests/bad_input/cloud_pcd_ascii_columns.pov:5:1: error: point_set: tests/bad_input/data/cloud_pcd_ascii_columns.pcd:16: expected 3 values, found 2
// an ASCII point line with two values for three fields
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_pcd_ascii_columns.pcd" }
