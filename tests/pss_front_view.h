// The orthographic front view the point-set acceptance test and bench_pss trace: rays down -z,
// the cloud's height filling 70% of the image, and the pinhole count over the hits.
#pragma once

#include <cstdint>
#include <vector>

#include "core/math.h"
#include "core/ray.h"

namespace pss::test {

struct FrontView {
  int width, height;
  Vec3 centre;  // of the cloud's box
  double pixel, z0;

  FrontView(const AABB& box, double h, int w, int hgt)
      : width(w), height(hgt), centre(box.center()), pixel((box.hi.y() - box.lo.y()) / (0.7 * hgt)),
        z0(box.hi.z() + 10 * h) {}

  Ray ray(int x, int y) const {
    return {Vec3(centre.x() + (x + 0.5 - 0.5 * width) * pixel, centre.y() + (0.5 * height - y - 0.5) * pixel, z0),
            Vec3(0, 0, -1)};
  }
};

// Pinholes: pixels that miss while their four neighbours hit (hit: one flag per pixel, rows
// top to bottom). Returns their indices.
inline std::vector<size_t> pinholes(const std::vector<uint8_t>& hit, int width, int height) {
  std::vector<size_t> out;
  const size_t w = size_t(width);
  for (int y = 1; y + 1 < height; ++y)
    for (int x = 1; x + 1 < width; ++x) {
      const size_t i = size_t(y) * w + size_t(x);
      if (!hit[i] && hit[i - 1] && hit[i + 1] && hit[i - w] && hit[i + w]) out.push_back(i);
    }
  return out;
}

}  // namespace pss::test
