// expect: tests/bad_input/cloud_missing_file.pov:5:13: error: point_set: cannot find file "data/cloud_not_there.ply"
// a missing file
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_not_there.ply" }
