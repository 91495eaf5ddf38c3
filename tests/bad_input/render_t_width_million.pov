// expect: --width: Value 1000000 not in range 1 to 65536
// exit: 2
// args: -W 1000000 -H 1000000
#version 3.7;
global_settings { assumed_gamma 1.0 }
sphere { 0, 1 }
