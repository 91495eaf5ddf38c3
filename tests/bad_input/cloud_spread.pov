// expect: tests/bad_input/cloud_spread.pov:5:1: error: point_set: the cloud spans 1e+12, more than 1e6 x its feature size 0.05: Embree's single-precision balls cannot resolve that (is a point far from the others?)
// one point at 1e12 in a unit sphere: floats cannot resolve the surface
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
point_set { "data/cloud_spread.xyz" feature_size 0.05 }
