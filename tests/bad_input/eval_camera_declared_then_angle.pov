// A declared camera takes only transforms (POV-Ray: "No matching } in 'camera', angle found").
// expect: tests/bad_input/eval_camera_declared_then_angle.pov:6:14: error: 'angle' cannot follow a declared camera (only transforms can)
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Cam = camera { location -5*z look_at 0 }
camera { Cam angle 30 }
sphere { 0, 1 pigment { rgb 1 } }
