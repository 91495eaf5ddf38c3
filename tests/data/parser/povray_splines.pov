// POV-Ray's spline values, printed by POV-Ray 3.7 itself into povray_splines.txt (next to
// this file), which tests/test_parser_language_splines.cpp compares pssray with:
//   povray +W1 +H1 -D povray_splines.pov 2>&1 | grep '^spline ' > povray_splines.txt
// Each line: spline <type> <t> <x> <y> <z> of the spline below (uneven parameters, given out of
// order, one point replaced), 9 decimals; also through a spline function (`fn`) and as
// another type (`as`).
#version 3.7;
global_settings { assumed_gamma 1 }
#declare Types = array[4] { "linear", "quadratic", "cubic", "natural" }
#macro Points()
  -1, <0, 0, 0>,
  0.5, <2, 1, 0>
  0, <1, 3, -1>
  2.5, <0, -2, 1>
  1.5, <3, 0, 0.5>
  0.5, <2, 2, 0>
#end
#declare S0 = spline { linear_spline Points() }
#declare S1 = spline { quadratic_spline Points() }
#declare S2 = spline { cubic_spline Points() }
#declare S3 = spline { natural_spline Points() }
#declare Ss = array[4] { S0, S1, S2, S3 }
#declare F = function { spline { natural_spline Points() } }
#for (I, 0, 3)
  #declare S = spline { Ss[I] }
  #for (T, -1.5, 3, 0.25)
    #declare V = S(T);
    #debug concat("spline ", Types[I], " ", str(T, 0, 2), " ", vstr(3, V, " ", 0, 9), "\n")
  #end
#end
#for (T, -1.5, 3, 0.25)
  #declare V = F(T);
  #debug concat("spline fn ", str(T, 0, 2), " ", vstr(3, V, " ", 0, 9), "\n")
  #declare V = S0(T, cubic_spline);
  #debug concat("spline as ", str(T, 0, 2), " ", vstr(3, V, " ", 0, 9), "\n")
#end
#declare Two = spline { cubic_spline 0, <1, 2> 1, <3, 6> }
#declare Three = spline { cubic_spline 0, <1, 2> 1, <3, 6> 2, <7, 7> }
#declare Quad2 = spline { quadratic_spline 0, <1, 2> 1, <3, 6> }
#for (T, -0.5, 2.5, 0.5)
  #debug concat("spline two ", str(T, 0, 2), " ", vstr(2, Two(T), " ", 0, 9), "\n")
  #debug concat("spline three ", str(T, 0, 2), " ", vstr(2, Three(T), " ", 0, 9), "\n")
  #debug concat("spline quad2 ", str(T, 0, 2), " ", vstr(2, Quad2(T), " ", 0, 9), "\n")
#end
