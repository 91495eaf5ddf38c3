// expect: tests/bad_input/eval_tiles_one_side.pov:5:24: error: 'tiles' needs a texture, 'tile2' and another texture
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -5 look_at 0 }
plane { y, 0 texture { tiles { tile2 texture { pigment { rgb 1 } } } } }
