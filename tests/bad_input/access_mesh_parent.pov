// expect: tests/bad_input/access_mesh_parent.pov:5:8: error: cannot read mesh file "../../CMakeLists.ply": it is outside the folders this scene may read (its own folder, the include folders and the working directory; --allow-read DIR adds one)
// a mesh file outside the folders the scene may read
camera { location <0, 0, -5> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
mesh { "../../CMakeLists.ply" }
