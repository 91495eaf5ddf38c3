// expect: tests/bad_input/eval_t_endless_recursion.pov:4:16: error: too many nested macro calls (limit 200)
#version 3.7;
global_settings { assumed_gamma 1.0 }
#macro Down(N) Down(N + 1) #end
Down(0)
