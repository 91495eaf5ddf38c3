// expect: tests/bad_input/parse_branch_half_block.pov:8:57: error: expected '}' to close 'union' at 8:1, found '#end'
// An #if whose branches each hold half of a block (hoisted over the union, as POV-Ray reads it
// on the tokens): the branch taken leaves the union open, so the error is where the #if ends.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -3 * z look_at 0 }
#declare W = 0;
union { sphere { 0, 1 } #if (W) } #else sphere { x, 1 } #end
