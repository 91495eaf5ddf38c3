// expect: tests/bad_input/eval_isosurface_container.pov:5:1: error: isosurface: contained_by takes a box or a sphere, found 'cone'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -5 look_at 0 }
isosurface { function { x } contained_by { cone { 0, 1, y, 0.5 } } }
