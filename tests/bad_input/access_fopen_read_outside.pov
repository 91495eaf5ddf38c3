// #fopen of a file outside the folders the scene may read: refused before it is opened.
// expect: tests/bad_input/access_fopen_read_outside.pov:5:10: error: cannot read #fopen file "/etc/passwd": it is outside the folders this scene may read (its own folder, the include folders and the working directory; --allow-read DIR adds one)
#version 3.7;
global_settings { assumed_gamma 1.0 }
#fopen F "/etc/passwd" read
