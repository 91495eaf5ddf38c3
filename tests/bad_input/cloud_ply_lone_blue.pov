// expect: tests/bad_input/cloud_ply_lone_blue.pov:5:1: error: point_set: tests/bad_input/data/cloud_ply_lone_blue.ply:3: uchar vertex property 'blue' is not part of a red, green, blue sequence (alpha only right after blue)
// a uchar blue without red and green (PCL writes it past the point)
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_ply_lone_blue.ply" }
