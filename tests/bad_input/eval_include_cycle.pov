// expect: tests/bad_input/data/cycle_a.inc:2:1: error: too many nested include files (limit 64)
#version 3.7;
#include "data/cycle_a.inc"
