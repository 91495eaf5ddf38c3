// expect: tests/bad_input/eval_t_point_set_bad_projection.pov:4:1: error: point_set: projection must be mls or apss, got rbf
#version 3.7;
global_settings { assumed_gamma 1.0 }
point_set { "../data/pointcloud/sphere_ascii.ply" projection rbf }
