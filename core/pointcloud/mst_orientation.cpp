// Consistent normal orientation by minimum-spanning-tree propagation (Hoppe et al. 1992).
// See orient_normals_outward in normals.h for the method and the seeding rule.
#include <algorithm>
#include <limits>
#include <numeric>
#include <queue>

#include "core/pointcloud/knn_graph.h"

namespace pss::detail {

namespace {

// Weight of the tangent-plane term: an edge leaving the tangent plane at 90 degrees costs as
// much as a 90-degree normal change. Pure Hoppe weights (1 - |n_i.n_j|) are zero for the
// antiparallel normals of the two sides of a thin sheet, so the tree happily crosses it and the
// flip test then makes the two sides agree, which is wrong.
constexpr double kTangentWeight = 1.0;

double edge_weight(const Vec3& pi, const Vec3& ni, const Vec3& pj, const Vec3& nj) {
  const Vec3 e = pj - pi;
  const double len = e.norm();
  const double off_plane = len > 0 ? 0.5 * (std::abs(ni.dot(e)) + std::abs(nj.dot(e))) / len : 0.0;
  return 1.0 - std::abs(ni.dot(nj)) + kTangentWeight * off_plane;
}

// Symmetric adjacency (compressed rows) from the directed kNN lists.
struct Adjacency {
  std::vector<std::size_t> start;
  std::vector<std::uint32_t> to;
};

Adjacency symmetric(const KnnGraph& graph, std::size_t n) {
  Adjacency adj;
  std::vector<std::size_t> degree(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < graph.k; ++j) ++degree[i], ++degree[graph.row(i)[j]];
  adj.start.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) adj.start[i + 1] = adj.start[i] + degree[i];
  adj.to.resize(adj.start[n]);
  std::vector<std::size_t> fill(adj.start.begin(), adj.start.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < graph.k; ++j) {
      const std::uint32_t m = graph.row(i)[j];
      adj.to[fill[i]++] = m;
      adj.to[fill[m]++] = std::uint32_t(i);
    }
  return adj;  // an edge in both lists appears twice; Prim's does not mind
}

}  // namespace

void orient_by_mst(const std::vector<Vec3>& points, std::vector<Vec3>& normals, const KnnGraph& graph) {
  const std::size_t n = points.size();
  if (n == 0) return;
  const Adjacency adj = symmetric(graph, n);

  // Seeds in order of decreasing z: the first unvisited point is the highest of its component.
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return points[a].z() > points[b].z() || (points[a].z() == points[b].z() && a < b);
  });

  struct Candidate {
    double weight;
    std::uint32_t node, parent;
    bool operator>(const Candidate& o) const { return weight > o.weight; }
  };
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> heap;
  std::vector<char> done(n, 0);
  // Prim's key: the cheapest known edge into each node. Pushing only improvements keeps the
  // lazy-deletion heap small (and skips the duplicate edges of mutual neighbours).
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  auto push_neighbours = [&](std::uint32_t u) {
    for (std::size_t e = adj.start[u]; e < adj.start[u + 1]; ++e) {
      const std::uint32_t v = adj.to[e];
      if (done[v]) continue;
      const double w = edge_weight(points[u], normals[u], points[v], normals[v]);
      if (w < best[v]) {
        best[v] = w;
        heap.push({w, v, u});
      }
    }
  };

  for (const std::uint32_t seed : order) {
    if (done[seed]) continue;
    if (normals[seed].z() < 0) normals[seed] = -normals[seed];
    done[seed] = 1;
    push_neighbours(seed);
    while (!heap.empty()) {
      const Candidate c = heap.top();
      heap.pop();
      if (done[c.node]) continue;  // lazy deletion: a cheaper edge got there first
      done[c.node] = 1;
      if (normals[c.node].dot(normals[c.parent]) < 0) normals[c.node] = -normals[c.node];
      push_neighbours(c.node);
    }
  }
}

}  // namespace pss::detail
