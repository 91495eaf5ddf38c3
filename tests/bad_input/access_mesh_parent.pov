// expect: PLACEHOLDER
// a mesh file outside the folders the scene may read
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
mesh { "../../CMakeLists.ply" }
