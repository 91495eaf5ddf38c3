// expect: tests/bad_input/cloud_pcd_compressed_lie.pov:5:1: error: point_set: tests/bad_input/data/cloud_pcd_compressed_lie.pcd: binary_compressed block of 20 bytes cannot unpack to the 12000000 the header declares
// a 20-byte compressed block claiming 12 MB unpacked
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_pcd_compressed_lie.pcd" }
