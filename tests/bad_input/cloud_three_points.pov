// expect: tests/bad_input/cloud_three_points.pov:5:1: error: point_set: tests/bad_input/data/cloud_three.xyz: needs at least 10 points for a surface fit, has 3
// only 3 points
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_three.xyz" }
