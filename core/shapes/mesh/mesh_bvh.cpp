#include "core/shapes/mesh/mesh_bvh.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace pss {

namespace {

constexpr int kBins = 16;
constexpr std::uint32_t kLeafSize = 4;  // at most this many triangles in a leaf, unless inseparable
constexpr int kMaxDepth = 64;           // traversal stack size (the build never goes deeper)

double half_area(const AABB& b) {
  if (b.empty()) return 0;
  const Vec3 d = b.hi - b.lo;
  return d.x() * d.y() + d.y() * d.z() + d.z() * d.x();
}

struct Range {
  std::uint32_t node, begin, end;
  int depth;
};

struct Split {
  int axis = -1;
  double position = 0;
  double cost = kInfinity;
};

// Binned SAH over the centroids of order[begin, end).
Split best_split(const std::vector<AABB>& boxes, const std::vector<Vec3>& centroids,
                 const std::vector<std::uint32_t>& order, std::uint32_t begin, std::uint32_t end) {
  AABB cbox;
  for (std::uint32_t i = begin; i < end; ++i) cbox.extend(centroids[order[i]]);
  Split best;
  for (int axis = 0; axis < 3; ++axis) {
    const double lo = cbox.lo[axis], extent = cbox.hi[axis] - lo;
    if (!(extent > 0)) continue;
    std::array<AABB, kBins> bin_box;
    std::array<std::uint32_t, kBins> bin_count{};
    auto bin_of = [&](std::uint32_t tri) {
      return std::min(kBins - 1, int((centroids[tri][axis] - lo) / extent * kBins));
    };
    for (std::uint32_t i = begin; i < end; ++i) {
      const int b = bin_of(order[i]);
      bin_box[size_t(b)].extend(boxes[order[i]]);
      ++bin_count[size_t(b)];
    }
    std::array<double, kBins> right_cost{};
    AABB acc;
    std::uint32_t n = 0;
    for (int b = kBins - 1; b > 0; --b) {
      acc.extend(bin_box[size_t(b)]);
      n += bin_count[size_t(b)];
      right_cost[size_t(b)] = half_area(acc) * n;
    }
    acc = AABB{};
    n = 0;
    for (int b = 0; b < kBins - 1; ++b) {
      acc.extend(bin_box[size_t(b)]);
      n += bin_count[size_t(b)];
      const double cost = half_area(acc) * n + right_cost[size_t(b + 1)];
      if (n > 0 && n < end - begin && cost < best.cost)
        best = {axis, lo + extent * (b + 1) / kBins, cost};
    }
  }
  return best;
}

}  // namespace

bool intersect_triangle(const Ray& ray, const Vec3& p0, const Vec3& e1, const Vec3& e2, double& t,
                        double& b1, double& b2) {
  const Vec3 p = ray.dir.cross(e2);
  const double det = e1.dot(p);
  if (det == 0 || !std::isfinite(det)) return false;
  const double inv = 1 / det;
  const Vec3 s = ray.origin - p0;
  b1 = s.dot(p) * inv;
  if (b1 < 0 || b1 > 1) return false;
  const Vec3 q = s.cross(e1);
  b2 = ray.dir.dot(q) * inv;
  if (b2 < 0 || b1 + b2 > 1) return false;
  t = e2.dot(q) * inv;
  return true;
}

MeshBvh::MeshBvh(const MeshData& mesh) : mesh_(mesh) { build(); }

void MeshBvh::build() {
  const std::size_t n = mesh_.triangles.size();
  if (n == 0) return;
  std::vector<AABB> boxes(n);
  std::vector<Vec3> centroids(n);
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    AABB b;
    for (int k : mesh_.triangles[i].v) b.extend(mesh_.vertices[size_t(k)]);
    boxes[i] = b;
    centroids[i] = b.center();
    order_[i] = std::uint32_t(i);
  }
  nodes_.reserve(2 * n / kLeafSize + 1);
  nodes_.push_back({});
  std::vector<Range> todo{{0, 0, std::uint32_t(n), 0}};
  while (!todo.empty()) {
    const Range r = todo.back();
    todo.pop_back();
    AABB box;
    for (std::uint32_t i = r.begin; i < r.end; ++i) box.extend(boxes[order_[i]]);
    nodes_[r.node].box = box;
    const std::uint32_t count = r.end - r.begin;
    Split s;
    if (count > kLeafSize && r.depth < kMaxDepth - 2) s = best_split(boxes, centroids, order_, r.begin, r.end);
    // A leaf when too small, too deep, inseparable (equal centroids), or not worth splitting.
    if (s.axis < 0 || s.cost >= half_area(box) * count) {
      nodes_[r.node].first = r.begin;
      nodes_[r.node].count = count;
      continue;
    }
    const auto mid = std::partition(order_.begin() + r.begin, order_.begin() + r.end,
                                    [&](std::uint32_t tri) { return centroids[tri][s.axis] < s.position; });
    const std::uint32_t m = std::uint32_t(mid - order_.begin());
    const std::uint32_t left = std::uint32_t(nodes_.size());
    nodes_.push_back({});
    nodes_.push_back({});
    nodes_[r.node].first = left;
    nodes_[r.node].count = 0;
    todo.push_back({left, r.begin, m, r.depth + 1});
    todo.push_back({left + 1, m, r.end, r.depth + 1});
  }
  nodes_.shrink_to_fit();
  tris_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& v = mesh_.triangles[order_[i]].v;
    const Vec3& p0 = mesh_.vertices[size_t(v[0])];
    tris_[i] = {p0, mesh_.vertices[size_t(v[1])] - p0, mesh_.vertices[size_t(v[2])] - p0};
  }
}

// Visits the leaves whose boxes the ray meets in (tmin, tmax); on_hit(hit) returns true to stop.
template <class OnHit>
void MeshBvh::traverse(const Ray& ray, double tmin, double tmax, OnHit&& on_hit) const {
  if (nodes_.empty()) return;
  const Vec3 inv_dir = ray.dir.cwiseInverse();
  std::array<std::uint32_t, kMaxDepth> stack;
  int top = 0;
  stack[size_t(top++)] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[size_t(--top)]];
    if (!node.box.hit(ray.origin, inv_dir, tmin, tmax)) continue;
    if (node.count == 0) {
      stack[size_t(top++)] = node.first;
      stack[size_t(top++)] = node.first + 1;
      continue;
    }
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
      MeshHit h;
      const Tri& tri = tris_[i];
      if (!intersect_triangle(ray, tri.p0, tri.e1, tri.e2, h.t, h.b1, h.b2)) continue;
      if (!(h.t > tmin && h.t < tmax)) continue;
      h.triangle = int(order_[i]);
      if (on_hit(h)) return;
    }
  }
}

void MeshBvh::all_hits(const Ray& ray, double tmin, double tmax, std::vector<MeshHit>& out) const {
  traverse(ray, tmin, tmax, [&](const MeshHit& h) {
    out.push_back(h);
    return false;
  });
}

std::size_t MeshBvh::count_hits(const Ray& ray, double tmin, double tmax) const {
  std::size_t n = 0;
  traverse(ray, tmin, tmax, [&](const MeshHit&) { return ++n, false; });
  return n;
}

bool MeshBvh::any_hit(const Ray& ray, double tmin, double tmax) const {
  bool found = false;
  traverse(ray, tmin, tmax, [&](const MeshHit&) { return found = true; });
  return found;
}

std::size_t MeshBvh::memory_bytes() const {
  return nodes_.capacity() * sizeof(Node) + tris_.capacity() * sizeof(Tri) + order_.capacity() * sizeof(std::uint32_t);
}

}  // namespace pss
