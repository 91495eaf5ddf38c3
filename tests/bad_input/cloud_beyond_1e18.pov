// expect: tests/bad_input/cloud_beyond_1e18.pov:5:1: error: point_set: tests/bad_input/data/cloud_all_far.xyz: needs at least 10 points for a surface fit, has 0 (after dropping 60 unusable points)
// every point at x = 2.4e18 (beyond the 1e15 bound: dropped)
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_all_far.xyz" }
