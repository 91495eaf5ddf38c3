// expect: tests/bad_input/eval_light_group_value.pov:6:48: error: expected an object identifier in 'light_group', found a float
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -5 look_at 0 }
#declare N = 2;
light_group { light_source { <1, 2, 3> rgb 1 } N }
