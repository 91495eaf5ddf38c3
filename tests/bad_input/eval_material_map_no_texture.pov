// expect: tests/bad_input/eval_material_map_no_texture.pov:4:24: error: a material_map needs its textures (one 'texture { }' per index)
#version 3.7;
global_settings { assumed_gamma 1 }
plane { z, 0 texture { material_map { png "data/palette4.png" } } }
