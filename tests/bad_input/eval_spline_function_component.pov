// expect: tests/bad_input/eval_spline_function_component.pov:7:40: error: 'F' gives a vector of 2 components, which has no '.z'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -5 * z look_at 0 }
light_source { <2, 4, -3>, rgb 1 }
#declare F = function { spline { 0, <0, 0> 1, <1, 1> } }
plane { z, 0 pigment { function { F(x).z } } }
