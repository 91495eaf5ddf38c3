// expect: pssray: --aov needs OpenEXR output (-o name.exr)
// exit: 2
// args: --aov depth
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 }
