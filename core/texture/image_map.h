// An image used as a pigment (image_map), a normal (bump_map) or a pattern (image_pattern):
// the pixels, how they are projected onto pattern space (map_type), interpolated and repeated.
#pragma once

#include <string>
#include <vector>

#include "core/color.h"
#include "core/math.h"

namespace pss {

struct ImageMap {
  int width = 0, height = 0;
  std::vector<Color> pixels;  // row 0 at the top; filter/transmit from the file's alpha or
                              // the scene's `filter`/`transmit` (all or per palette index)
  int map_type = 0;      // 0 planar, 1 spherical, 2 cylindrical, 5 torus
  int interpolate = 0;   // 0 none, 2 bilinear, 4 normalized distance
  bool once = false;     // no tiling: outside the unit square the image is clear
  bool use_alpha = true; // bump_map / image_pattern: use_color / use_index / use_alpha choices
  double major_radius = 1;  // map_type 5

  // The colour at a point of pattern space. `inside` is false where `once` leaves the point
  // off the image (POV-Ray then shows nothing: a fully transmitting clear colour).
  Color lookup(const Vec3& p, bool& inside) const;
  // Grey value in [0,1] at a point (bump_map, image_pattern).
  double gray(const Vec3& p) const;
};

}  // namespace pss
