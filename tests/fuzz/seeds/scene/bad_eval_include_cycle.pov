#version 3.7;
#include "data/cycle_a.inc"
