// expect: --width: Value 0 not in range 1 to 65536
// exit: 2
// args: -W 0
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 }
