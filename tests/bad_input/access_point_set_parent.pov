// A point-set data file reached through .. out of the readable folders.
// expect: tests/bad_input/access_point_set_parent.pov:6:3: error: point_set: cannot read file "../../../../cloud.ply": it is outside the folders this scene may read (its own folder, the include folders and the working directory; --allow-read DIR adds one)
#version 3.7;
global_settings { assumed_gamma 1.0 }
point_set {
  "../../../../cloud.ply"
}
