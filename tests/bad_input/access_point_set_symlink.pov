// A point-set data file that is a symbolic link out of the scene's folder.
// expect: tests/bad_input/access_point_set_symlink.pov:5:13: error: point_set: cannot read file "data/access_link_out.ply": it is outside the folders this scene may read (its own folder, the include folders and the working directory; --allow-read DIR adds one)
#version 3.7;
global_settings { assumed_gamma 1.0 }
point_set { "data/access_link_out.ply" feature_size 0.1 }
