// expect: tests/bad_input/cloud_ply_huge_count.pov:5:1: error: point_set: tests/bad_input/data/cloud_huge_count.ply: truncated file: header declares 3000000000 vertices, file has 1
// a binary header claiming 3e9 vertices in a 136-byte file
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_huge_count.ply" }
