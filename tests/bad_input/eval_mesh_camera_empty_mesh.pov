// expect: tests/bad_input/eval_mesh_camera_empty_mesh.pov:5:28: error: mesh: has no triangles
#version 3.7;
global_settings { assumed_gamma 1 }
// A camera mesh with no faces: no pixel would have a ray.
camera { mesh_camera { 1 0 mesh { } } }
sphere { 0, 1 pigment { rgb 1 } }
