// The --stats path is a folder: the statistics file could never be renamed into place.
// args: --stats tests/bad_input/data
// expect: pssray: error: tests/bad_input/data: cannot write: Is a directory
// seconds: 5
#version 3.7;
global_settings { assumed_gamma 1.0 }
#while (1) #end
