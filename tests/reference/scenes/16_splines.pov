// Splines and vector functions (parser/language/eval_spline.cpp): a cubic spline's points as
// spheres, a natural spline function as a pattern, a transform function moving an object, and
// shapes.inc's Round_Box, whose #if opens the merge that the text after its #end closes.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "shapes.inc"
#include "transforms.inc"
camera { location <0, 1.5, -5> look_at <0, 0.3, 0> angle 50 }
light_source { <-3, 6, -4>, rgb 1 }
#declare Path = spline {
  cubic_spline
  -0.25, <-2, 0, 1>, 0, <-1.5, 0, 0>, 0.25, <-0.5, 0.8, -0.5>, 0.5, <0.5, 0.2, 0>,
  0.75, <1.5, 0.9, 0.5>, 1, <2, 0, 1>, 1.25, <2.5, 0, 2>
}
#declare Ramp = function { spline { natural_spline 0, <0, 0>, 0.3, <0.9, 0>, 0.6, <0.2, 0>, 1, <1, 0> } }
#declare Swing = function { transform { rotate 30 * y } }
box {
  <-3, -0.5, 0>, <3, 2.5, 0.1>
  translate 2 * z
  pigment {
    function { Ramp(x - floor(x)).x }
    color_map { [0 rgb <0.1, 0.2, 0.6>] [1 rgb <1, 0.9, 0.5>] }
  }
  finish { ambient 0.2 }
}
#for (I, 0, 20)
  sphere { Path(I / 20), 0.08 pigment { rgb <1, I / 20, 0> } }
#end
object {
  Round_Box(<-0.4, -0.5, -0.4>, <0.4, -0.1, 0.4>, 0.1, 1)
  pigment { rgb 0.8 }
  translate Swing(1.5, 0, -1)
}
