// expect: tests/bad_input/cloud_empty_file.pov:5:1: error: point_set: tests/bad_input/data/cloud_empty.ply: empty file
// an empty file
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_empty.ply" }
