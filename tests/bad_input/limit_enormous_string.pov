// expect: tests/bad_input/limit_enormous_string.pov:5:16: error: concat() result longer than 1000000 characters
#version 3.7;
#declare S = "0123456789";
#while (1)
  #declare S = concat(S, S);
#end
