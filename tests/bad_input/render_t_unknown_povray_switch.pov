// expect: pssray: unknown POV-Ray option '+Q9'
// exit: 2
// args: +Q9
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 }
