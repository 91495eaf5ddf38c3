// expect: tests/bad_input/eval_t_warp_kind.pov:4:46: error: 'black_hole' in a 'repeat' warp (one kind per warp { })
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 pigment { bozo warp { repeat x black_hole 0, 1 } } }
