// A colour as POV-Ray carries it: rgb plus filter (light passes tinted by rgb) and transmit
// (light passes untinted).
#pragma once

#include "core/math.h"

namespace pss {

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
  // Linear blend of all five channels, as colour maps blend.
  static Color mix(const Color& a, const Color& b, double w) {
    return {a.rgb + w * (b.rgb - a.rgb), a.filter + w * (b.filter - a.filter),
            a.transmit + w * (b.transmit - a.transmit)};
  }
};

}  // namespace pss
