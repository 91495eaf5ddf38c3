// expect: PLACEHOLDER
// a mesh file type pssray does not read
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
mesh { "data/mesh_unknown.stl" }
