// expect: tests/bad_input/eval_t_for_zero_step.pov:4:17: error: #for step must not be zero
#version 3.7;
global_settings { assumed_gamma 1.0 }
#for (I, 0, 10, 0)
  sphere { I * x, 0.5 }
#end
