// expect: tests/bad_input/parse_slope_block_unclosed.pov:4:35: error: expected '}' to close 'slope' at 4:31, found ']'
// POV-Ray 3.7's braced slope { } must be closed before anything else.
camera { location <0, 0, -3> look_at 0 }
sphere { 0, 1 pigment { slope { x ] } } }
