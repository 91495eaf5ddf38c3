// expect: tests/bad_input/cloud_ply_nan.pov:5:1: error: point_set: tests/bad_input/data/cloud_nan.ply: needs at least 10 points for a surface fit, has 9 (after dropping 3 unusable points)
// NaN and infinite coordinates: dropped, and then too few points remain
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_nan.ply" }
