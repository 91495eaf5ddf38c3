// expect: tests/bad_input/eval_spline_parameter_alone.pov:6:33: error: this spline parameter has no point after it
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -5 * z look_at 0 }
light_source { <2, 4, -3>, rgb 1 }
#declare P = spline { 0, <0, 0> 1 }
sphere { P(0.5), 1 pigment { rgb 1 } }
