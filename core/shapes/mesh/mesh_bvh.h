// A bounding volume hierarchy over a mesh's triangles (binned SAH, double precision), for
// all-hits queries (CSG crossing lists, parity) and any-hit queries (shadows). Its answers
// are those of testing every triangle (tests/test_shapes_mesh.cpp checks this).
#pragma once

#include <cstdint>
#include <vector>

#include "core/shapes/mesh/mesh_data.h"
#include "core/ray.h"

namespace pss {

struct MeshHit {
  double t;
  int triangle;
  double b1, b2;  // barycentric weights of vertices 1 and 2 (vertex 0: 1 - b1 - b2)
};

class MeshBvh {
 public:
  explicit MeshBvh(const MeshData& mesh);

  // Appends every triangle hit with t in (tmin, tmax), unsorted.
  void all_hits(const Ray& ray, double tmin, double tmax, std::vector<MeshHit>& out) const;
  // How many triangles are hit with t in (tmin, tmax) (parity inside tests; allocates nothing).
  std::size_t count_hits(const Ray& ray, double tmin, double tmax) const;
  // Whether any triangle is hit with t in (tmin, tmax).
  bool any_hit(const Ray& ray, double tmin, double tmax) const;

  AABB bounds() const { return nodes_.empty() ? AABB{} : nodes_[0].box; }
  std::size_t node_count() const { return nodes_.size(); }
  std::size_t memory_bytes() const;

 private:
  struct Node {
    AABB box;
    std::uint32_t first;  // leaf: first index into order_; inner: index of the left child
    std::uint32_t count;  // leaf: triangle count (> 0); inner: 0 (right child = left + 1)
  };
  struct Tri {  // a triangle's vertices, copied so a leaf's tests touch one cache line each
    Vec3 p0, e1, e2;
  };
  const MeshData& mesh_;
  std::vector<Node> nodes_;
  std::vector<Tri> tris_;  // in leaf order
  std::vector<std::uint32_t> order_;  // leaf order -> triangle index

  void build();
  template <class OnHit>
  void traverse(const Ray& ray, double tmin, double tmax, OnHit&& on_hit) const;
};

// Moller-Trumbore, two-sided: the hit's t and barycentrics, false when the ray misses (or is
// parallel to) the triangle p0, p0 + e1, p0 + e2.
bool intersect_triangle(const Ray& ray, const Vec3& p0, const Vec3& e1, const Vec3& e2, double& t,
                        double& b1, double& b2);

}  // namespace pss
