// #fopen for writing without an --allow-write folder: a scene writes nothing by default.
// expect: tests/bad_input/access_fopen_write.pov:5:10: error: cannot write #fopen file "/tmp/pssray_fopen_write.txt": it is outside the folders this scene may write (none unless --allow-write DIR gives one)
#version 3.7;
global_settings { assumed_gamma 1.0 }
#fopen F "/tmp/pssray_fopen_write.txt" write
#write (F, "never written\n")
