// The --stats path goes through a regular file (this scene): reported before parsing.
// args: --stats tests/bad_input/out_stats_under_file.pov/stats.json
// expect: pssray: error: tests/bad_input/out_stats_under_file.pov/stats.json: cannot write: Not a directory
// seconds: 5
#version 3.7;
global_settings { assumed_gamma 1.0 }
#while (1) #end
