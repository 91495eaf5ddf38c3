// fog { }: POV-Ray 3.7's constant and ground fog. A ray's colour is blended with the fog
// colour by how much fog lies between its start and what it meets (the background: a very
// long way). The fog does not light anything and casts no shadow.
#pragma once

#include "core/color.h"
#include "core/math.h"
#include "core/ray.h"
#include "core/texture/pattern.h"
#include "core/transform.h"

namespace pss {

struct Fog {
  enum class Type { Constant, Ground };
  Type type = Type::Constant;
  double distance = 0;  // 0: the fog is off (POV-Ray ignores |distance| <= 1e-10)
  Color color;          // filter: the share of the light behind tinted by the colour;
                        // transmit: the least share of it that gets through
  Vec3 up = Vec3::UnitY();  // unit; ground fog heights are measured along it
  double offset = 0;        // ground fog: full density below this height
  double alt = 0;           // ground fog: density 1 / (1 + ((h - offset) / alt)^2) above it
  bool turbulent = false;
  Turbulence turbulence;  // amount scales the point, octaves/omega/lambda the sum
  double turb_depth = 0.5;
  Transform xf;         // fog to world: where turbulence is evaluated
  int noise_generator = 2;

  // The share of the light from `length` along the ray that gets through this fog alone
  // (before the transmit floor).
  double attenuation(const Ray& ray, double length) const;
};

// The distance POV-Ray gives a ray that meets nothing (its BOUND_HUGE); fog integrals over a
// missed ray run this far.
constexpr double kFogMissDistance = 2.0e10;

// Applies every fog to `color`, the light arriving along the ray from `length` away.
RGB apply_fogs(const std::vector<Fog>& fogs, const Ray& ray, double length, const RGB& color);
// The share of a light's light that gets through every fog over `length` along the ray
// (media_attenuation: the fogs dim the light but add none of their colour).
RGB fog_transmittance(const std::vector<Fog>& fogs, const Ray& ray, double length);

}  // namespace pss
