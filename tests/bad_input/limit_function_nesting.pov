// expect: tests/bad_input/limit_function_nesting.pov:10:30: error: functions nest too deep (limit 1024)
#version 3.7;
global_settings { assumed_gamma 1 }
// a chain of functions each calling the last: a bound, not a stack overflow
#declare F = function(a) { a + 1 }
#declare I = 0;
#while (I < 2000)
  #declare G = function(a) { F(a) * 2 }
  #undef F
  #declare F = function(a) { G(a) }
  #undef G
  #declare I = I + 1;
#end
sphere { 0, 1 pigment { function { F(x) } } }
