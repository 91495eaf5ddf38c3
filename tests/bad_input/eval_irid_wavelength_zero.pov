// expect: tests/bad_input/eval_irid_wavelength_zero.pov:4:35: error: irid_wavelength must have no component equal to 0
#version 3.7;
global_settings { assumed_gamma 1 }
global_settings { irid_wavelength 0 }
sphere { 0, 1 finish { irid { 0.5 thickness 0.3 } } }
