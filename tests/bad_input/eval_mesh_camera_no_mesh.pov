// expect: tests/bad_input/eval_mesh_camera_no_mesh.pov:5:10: error: mesh_camera needs a mesh or mesh2 after its numbers
#version 3.7;
global_settings { assumed_gamma 1 }
// A mesh camera without its mesh: nothing to start rays from.
camera { mesh_camera { 1 0 } }
sphere { 0, 1 pigment { rgb 1 } }
