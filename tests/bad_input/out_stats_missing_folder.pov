// The --stats file's folder does not exist: reported before the scene is read (the
// endless loop below is never run), nothing written.
// args: --stats tests/bad_input/no_such_folder/stats.json
// expect: pssray: error: tests/bad_input/no_such_folder/stats.json: cannot write: No such file or directory
// seconds: 5
#version 3.7;
global_settings { assumed_gamma 1.0 }
#while (1) #end
