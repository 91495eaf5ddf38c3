// expect: tests/bad_input/cloud_pcd_points_only.pov:5:1: error: point_set: tests/bad_input/data/cloud_pcd_points_only.pcd: truncated file: header declares 4000000000 points, file has 12
// POINTS 4e9 without WIDTH (PCL allocates POINTS points)
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_pcd_points_only.pcd" }
