// expect: The following argument was not expected: --bogus
// exit: 2
// args: --bogus
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 }
