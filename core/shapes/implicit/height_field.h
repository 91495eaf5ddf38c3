// height_field { png "file" | function W, H { F } smooth water_level w }: POV-Ray's height
// field, a grid of W x H heights over the unit square of the x-z plane (x = column / (W-1),
// z = 1 - row / (H-1): the image's top row is at z = 1), each square of four heights cut into
// two triangles along its x + z diagonal, as POV-Ray cuts it. The solid is what lies below the
// surface over the square (down to y = -10^4: POV-Ray's has no floor); its sides and floor are
// boundaries with no surface.
// Triangles below water_level are not seen.
#pragma once

#include <memory>
#include <vector>

#include "core/shape.h"

namespace pss {

struct HeightFieldParams {
  int columns = 0, rows = 0;   // grid points in x and z (both >= 2)
  std::vector<double> heights;  // columns * rows, [z * columns + x] with z = 0 the near edge; in [0, 1)
  bool smooth = false;          // normals interpolated from the grid points' (POV-Ray's)
  double water_level = 0;
};

// The most grid points accepted (an image is bounded by image_file.h already).
inline constexpr long long kMaxHeightFieldPoints = 1LL << 24;  // ~0.4 GB with smooth normals

// Throws ShapeError on a grid smaller than 2 x 2, a size mismatch or non-finite heights.
std::unique_ptr<Shape> make_height_field(HeightFieldParams params);

}  // namespace pss
