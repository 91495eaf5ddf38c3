// expect: tests/bad_input/eval_t_missing_point_set_file.pov:4:13: error: point_set: cannot find file "t_no_such_cloud.ply"
#version 3.7;
global_settings { assumed_gamma 1.0 }
point_set { "t_no_such_cloud.ply" }
