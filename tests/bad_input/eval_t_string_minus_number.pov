// expect: tests/bad_input/eval_t_string_minus_number.pov:4:14: error: expected a float or vector operand of '-', found a string
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare S = "a" - 1;
