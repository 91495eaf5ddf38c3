// expect: tests/bad_input/eval_macro_recursion.pov:3:19: error: too many nested macro calls (limit 200)
#version 3.7;
#macro Forever(N) Forever(N + 1) #end
Forever(0)
