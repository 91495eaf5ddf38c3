// expect: tests/bad_input/eval_t_point_set_sphere_radius.pov:4:1: error: point_set: sphere_radius must lie in (0.5, 1], got 0.3
#version 3.7;
global_settings { assumed_gamma 1.0 }
point_set { "../data/pointcloud/sphere_ascii.ply" sphere_radius 0.3 }
