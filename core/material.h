// Finish and interior, POV-Ray's model (reference manual r3_4, "Finish", "Interior").
// Pigments, normals and textures are in core/texture/.
#pragma once

#include "core/color.h"
#include "core/math.h"

namespace pss {

struct Finish {
  RGB ambient = RGB::Constant(0.1);
  double diffuse = 0.6;
  double diffuse_back = 0.0;  // diffuse A, B: the second value lights the back side
  // `albedo`: the value is the total reflected, so the lobe's peak is scaled up by
  // (brilliance+1)/2, (phong_size+1)/2 and (1/r+2)/(4(2-2^(-0.5/r))) (measured).
  bool diffuse_albedo = false;
  double brilliance = 1.0;
  double phong = 0.0;
  double phong_size = 40.0;
  bool phong_albedo = false;
  double specular = 0.0;
  double roughness = 0.05;
  bool specular_albedo = false;
  double metallic = 0.0;  // 0..1: highlights take the pigment colour by this amount
  RGB emission = RGB::Zero();
  double crand = 0.0;
  // reflection { [min] max fresnel falloff exponent metallic }; `reflection c` sets both.
  RGB reflection = RGB::Zero();      // the only value, or variable reflection's maximum (grazing)
  RGB reflection_min = RGB::Zero();  // variable reflection's minimum (facing the viewer)
  // Whether reflection_min applies: two colours given, or one with fresnel (then min is 0);
  // otherwise the reflection is `reflection` at every angle.
  bool reflection_variable = false;
  bool reflection_fresnel = false;
  double reflection_falloff = 1.0;
  double reflection_exponent = 1.0;  // the reflected colour is raised to 1/exponent
  double reflection_metallic = 0.0;
  bool conserve_energy = false;
  // irid { amount thickness turbulence }
  double irid = 0.0;
  double irid_thickness = 0.0;
  double irid_turbulence = 0.0;
};

struct Interior {
  double ior = 1.0;
  double fade_distance = 0.0;  // 0: no fading
  double fade_power = 0.0;
  RGB fade_color = RGB::Zero();
  double dispersion = 1.0;
  int dispersion_samples = 7;
  double caustics = 0.0;
};

}  // namespace pss
