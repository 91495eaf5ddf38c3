// expect: tests/bad_input/cloud_pcd_truncated.pov:5:1: error: point_set: tests/bad_input/data/cloud_truncated.pcd: truncated file: header declares 15 points, file has 12
// a binary body cut short (15 points declared, 12 present)
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_truncated.pcd" }
