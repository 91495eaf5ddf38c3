// expect: tests/bad_input/cloud_identical.pov:5:1: error: point_set: tests/bad_input/data/cloud_identical.xyz: needs at least 10 points for a surface fit, has 1 (after merging 19 duplicates)
// 20 points all at one place
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_identical.xyz" }
