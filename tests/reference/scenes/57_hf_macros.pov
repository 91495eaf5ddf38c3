// shapes.inc's height-field macros (incdemo/shapes.pov): HF_Square and HF_Sphere build their
// mesh2 inline through HFCreate_, whose #if (WriteFile) branches each carry half of a block or
// of a #write argument list (parser/language/hoisted_branches.h). Smooth normals on the square,
// flat faces and UV heights on the sphere.
#version 3.7;
#include "shapes.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -4.2> look_at <0, 0.3, 0> angle 50 }
light_source { <-6, 10, -8>, rgb 1 }
light_source { <5, 4, -6>, rgb 0.4 }
background { rgb <0.2, 0.25, 0.35> }

#declare Waves = function(x, y, z) { 0.5 + 0.5 * sin(9 * x) * cos(7 * z) }
#declare Rings = function(u, v, w) { 0.5 + 0.5 * sin(20 * u) }

object {
  HF_Square(Waves, off, off, <24, 20>, on, "", <-1.1, 0, -1.1>, <1.1, 0.35, 1.1>)
  pigment { rgb <0.9, 0.7, 0.4> }
  finish { phong 0.6 phong_size 30 }
  translate <-0.6, 0, 0.4>
}
object {
  HF_Sphere(Rings, on, off, <20, 16>, off, "", <0, 0, 0>, 0.45, 0.15)
  pigment { rgb <0.4, 0.7, 1> }
  translate <0.95, 0.55, -0.5>
}
