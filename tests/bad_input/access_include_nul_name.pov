// A file name with a NUL byte: the system would open "/etc/passwd", not the name checked.
// expect: tests/bad_input/access_include_nul_name.pov:5:10: error: cannot read include file: its name contains a NUL byte
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include concat("/etc/passwd", chr(0), ".inc")
