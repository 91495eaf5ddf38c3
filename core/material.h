// Surface appearance, POV-Ray's model: pigment (colour with filter/transmit), finish, interior.
#pragma once

#include <memory>
#include <vector>

#include "core/math.h"
#include "core/transform.h"

namespace pss {

// A colour as POV-Ray carries it: rgb plus filter (light passes tinted by rgb) and transmit
// (light passes untinted).
struct Color {
  RGB rgb = RGB::Zero();
  double filter = 0;
  double transmit = 0;

  static Color gray(double v) { return {RGB::Constant(v), 0, 0}; }
  // Light that passes through a surface of this colour (3.7 semantics: rgb*f + t).
  RGB transmitted() const { return rgb * filter + transmit; }
  bool operator==(const Color& o) const {
    return (rgb == o.rgb).all() && filter == o.filter && transmit == o.transmit;
  }
};

// A pigment evaluates to a colour at a world-space point. Patterns work in pattern space:
// pattern_space maps pattern space to world space (the pigment's transforms plus the
// transforms of the object applied after the pigment was given).
class Pigment {
 public:
  enum class Kind { Solid, Checker };
  Kind kind = Kind::Solid;
  Color color;                                   // Solid
  std::vector<std::shared_ptr<const Pigment>> entries;  // Checker: two sub-pigments
  Transform pattern_space;

  Color eval(const Vec3& world_p) const;
};

struct Finish {
  RGB ambient = RGB::Constant(0.1);
  double diffuse = 0.6;
  double brilliance = 1.0;
  double phong = 0.0;
  double phong_size = 40.0;
  double specular = 0.0;
  double roughness = 0.05;
  RGB reflection = RGB::Zero();
  double metallic = 0.0;  // 0..1: highlights take the pigment colour by this amount
  RGB emission = RGB::Zero();
};

struct Interior {
  double ior = 1.0;
};

struct Texture {
  std::shared_ptr<const Pigment> pigment;  // never null once built
  Finish finish;
};

}  // namespace pss
