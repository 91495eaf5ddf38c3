// POV-Ray's rand() sequences, printed by POV-Ray 3.7 itself into povray_rand.txt (next to this
// file), which tests/test_parser_language_builtins.cpp compares pssray with:
//   povray +W1 +H1 -D povray_rand.pov 2>&1 | grep '^rand ' > povray_rand.txt
// Each line: rand <seed> <n> <the n-th number of rand(seed(<seed>))>, 12 decimals (one a line:
// POV-Ray's console wraps long lines).
#version 3.7;
#declare Seeds = array[8] { 0, 1, 42, -7, 3.7, 123456789, 2147483647, 1e20 }
#for (I, 0, 7)
  #declare S = seed(Seeds[I]);
  #for (J, 1, 8)
    #debug concat("rand ", str(Seeds[I], 0, -1), " ", str(J, 0, 0), " ", str(rand(S), 0, 12), "\n")
  #end
#end
