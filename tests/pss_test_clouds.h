// Point clouds built in code for the pss tests: no file loading involved.
#pragma once

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "core/pointcloud/point_cloud.h"

namespace pss::test {

// Vertices of the icosahedron subdivided `level` times, on the unit sphere (level 5: 10,242),
// with radial normals.
inline PointCloud icosphere(int level) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[static_cast<size_t>(a)] + v[static_cast<size_t>(b)]).normalized());
      const int id = static_cast<int>(v.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<std::array<int, 3>> g;
    for (const auto& tri : f) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      g.push_back({tri[0], a, c});
      g.push_back({tri[1], b, a});
      g.push_back({tri[2], c, b});
      g.push_back({a, b, c});
    }
    f = std::move(g);
  }
  PointCloud cloud;
  cloud.points = v;
  cloud.normals = v;
  return cloud;
}

// A torus around the z axis (major radius R, minor r), nu x nv samples, outward normals.
inline PointCloud torus(double R, double r, int nu, int nv) {
  PointCloud cloud;
  for (int i = 0; i < nu; ++i) {
    const double a = 2 * kPi * i / nu;
    for (int j = 0; j < nv; ++j) {
      const double b = 2 * kPi * (j + 0.5 * (i % 2)) / nv;
      const Vec3 n(std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), std::sin(b));
      const Vec3 c(R * std::cos(a), R * std::sin(a), 0);
      cloud.points.push_back(c + r * n);
      cloud.normals.push_back(n);
    }
  }
  return cloud;
}

inline bool inside_torus(const Vec3& p, double R, double r) {
  const double q = std::hypot(p.x(), p.y()) - R;
  return q * q + p.z() * p.z() < r * r;
}

// The graph z = f(x, y) sampled on a square grid (2k+1)^2 of spacing s centred at the origin,
// with upward unit normals from the gradient (fx, fy).
template <class F, class G>
inline PointCloud height_field(int k, double s, F f, G grad) {
  PointCloud cloud;
  for (int i = -k; i <= k; ++i)
    for (int j = -k; j <= k; ++j) {
      const double x = i * s, y = j * s;
      const auto [gx, gy] = grad(x, y);
      cloud.points.emplace_back(x, y, f(x, y));
      cloud.normals.push_back(Vec3(-gx, -gy, 1).normalized());
    }
  return cloud;
}

}  // namespace pss::test
