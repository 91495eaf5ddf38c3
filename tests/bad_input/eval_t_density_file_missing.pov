// expect: tests/bad_input/eval_t_density_file_missing.pov:4:42: error: cannot find file "nofile.df3"
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { density_file df3 "nofile.df3" interpolate 1 } }
