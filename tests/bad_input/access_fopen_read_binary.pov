// #read of a binary file: refused as a whole, none of its bytes echoed.
// expect: tests/bad_input/access_fopen_read_binary.pov:5:10: error: #fopen file "data/access_binary.ply" is not a text file (it contains NUL bytes)
#version 3.7;
global_settings { assumed_gamma 1.0 }
#fopen F "data/access_binary.ply" read
#read (F, A)
