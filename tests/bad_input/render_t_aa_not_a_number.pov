// expect: pssray: --aa needs a number
// exit: 2
// args: --aa nan
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 }
