#include "core/shapes/mesh/mesh_shape.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/shapes/mesh/mesh_bvh.h"
#include "core/shapes/shape_util.h"

namespace pss {

namespace {

using namespace shapes_detail;

struct MeshScratch {
  std::vector<MeshHit> hits;
};

class MeshShape final : public Shape {
 public:
  MeshShape(std::shared_ptr<const MeshData> mesh, std::optional<Vec3> inside_vector, const char* keyword)
      : mesh_(std::move(mesh)), bvh_(*mesh_), inside_vector_(inside_vector), keyword_(keyword),
        closed_(inside_vector && is_closed(*mesh_)) {}

  // Along a ray, a solid's inside state is POV-Ray's parity test along inside_vector. On a
  // closed mesh every line crosses it an even number of times, so the state simply flips at
  // each crossing from the parity of the crossings before tmin on the same line. A mesh with
  // holes (most scans) gets the test itself on each stretch between crossings, so CSG keeps
  // exactly the surfaces POV-Ray keeps; a crossing that changes nothing is a surface only.
  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext& ctx) const override {
    std::vector<MeshHit>& hits = ctx.scratch.get<MeshScratch>().hits;
    hits.clear();
    bvh_.all_hits(ray, closed_ ? -kInfinity : tmin, tmax, hits);
    std::sort(hits.begin(), hits.end(), [](const MeshHit& a, const MeshHit& b) {
      return a.t < b.t || (a.t == b.t && a.triangle < b.triangle);
    });
    bool inside = false;
    std::size_t i = 0;
    if (closed_)
      for (; i < hits.size() && hits[i].t <= tmin; ++i) inside = !inside;
    else if (inside_vector_)
      inside = this->inside(ray.at(tmin));
    const bool inside_at_start = inside;
    for (; i < hits.size(); ++i) {
      const MeshHit& h = hits[i];
      const bool before = inside;
      if (closed_) inside = !inside;
      else if (inside_vector_) inside = this->inside(ray.at(stretch_after(hits, i, tmax)));
      out.push_back({h.t, normal_at(h, ray.dir, inside, before != inside), inside, h.triangle});
    }
    return inside_at_start;
  }

  bool occluded(const Ray& ray, double tmin, double tmax, ThreadContext&) const override {
    return bvh_.any_hit(ray, tmin, tmax);
  }

  bool inside(const Vec3& p) const override {
    if (!inside_vector_) return false;
    return bvh_.count_hits({p, *inside_vector_, nullptr}, 0, kInfinity) % 2 == 1;
  }

  AABB bounds() const override { return bvh_.bounds(); }
  const char* name() const override { return keyword_; }

  bool uv(const Vec3& p, int surface_id, double& u, double& v) const override {
    const MeshTriangle& tri = triangle(surface_id);
    if (tri.uv[0] < 0) return false;
    const Vec3 w = barycentric(tri, p);
    const Eigen::Vector2d uv = w[0] * mesh_->uvs[size_t(tri.uv[0])] + w[1] * mesh_->uvs[size_t(tri.uv[1])] +
                               w[2] * mesh_->uvs[size_t(tri.uv[2])];
    u = uv.x(), v = uv.y();
    return true;
  }

  int texture_slot(int surface_id) const override { return triangle(surface_id).texture; }

  const MeshBvh& bvh() const { return bvh_; }

 private:
  std::shared_ptr<const MeshData> mesh_;
  MeshBvh bvh_;
  std::optional<Vec3> inside_vector_;
  const char* keyword_;
  bool closed_;  // a solid whose every edge (by vertex position) joins exactly two triangles

  // A point of the stretch after crossing i: halfway to the next one, or to tmax, or (no hits
  // beyond) anywhere further.
  static double stretch_after(const std::vector<MeshHit>& hits, std::size_t i, double tmax) {
    const double t = hits[i].t;
    if (i + 1 < hits.size()) return 0.5 * (t + hits[i + 1].t);
    return std::isfinite(tmax) ? 0.5 * (t + tmax) : t + 1 + std::abs(t);
  }

  static bool is_closed(const MeshData& m) {
    std::map<std::array<double, 3>, int> ids;  // vertices by position: mesh { } repeats them
    std::vector<int> id(m.vertices.size());
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
      id[i] = ids.emplace(std::array<double, 3>{m.vertices[i].x(), m.vertices[i].y(), m.vertices[i].z()}, int(ids.size()))
                  .first->second;
    std::map<std::pair<int, int>, int> edges;
    for (const MeshTriangle& t : m.triangles)
      for (int k = 0; k < 3; ++k) {
        const int a = id[size_t(t.v[size_t(k)])], b = id[size_t(t.v[size_t((k + 1) % 3)])];
        if (a == b) return false;  // a degenerate triangle: a possible leak
        ++edges[std::minmax(a, b)];
      }
    for (const auto& [edge, count] : edges)
      if (count != 2) return false;
    return true;
  }

  const MeshTriangle& triangle(int id) const {
    return mesh_->triangles[std::min(size_t(std::max(id, 0)), mesh_->triangles.size() - 1)];
  }
  const Vec3& vertex(const MeshTriangle& t, int k) const { return mesh_->vertices[size_t(t.v[size_t(k)])]; }

  // The interpolated normal of a smooth triangle, else the face's; a solid's faces toward the
  // outside (against the ray when it enters), smooth normals on the same side.
  Vec3 normal_at(const MeshHit& h, const Vec3& dir, bool entering, bool changes_state) const {
    const MeshTriangle& tri = mesh_->triangles[size_t(h.triangle)];
    Vec3 g = (vertex(tri, 1) - vertex(tri, 0)).cross(vertex(tri, 2) - vertex(tri, 0));
    if (changes_state && (g.dot(dir) < 0) != entering) g = -g;
    if (tri.n[0] < 0) return g;
    const Vec3 n = (1 - h.b1 - h.b2) * mesh_->normals[size_t(tri.n[0])] + h.b1 * mesh_->normals[size_t(tri.n[1])] +
                   h.b2 * mesh_->normals[size_t(tri.n[2])];
    if (!(n.squaredNorm() > 0)) return g;
    return n.dot(g) < 0 ? Vec3(-n) : n;
  }

  // Barycentric weights of a point of the triangle's plane.
  Vec3 barycentric(const MeshTriangle& tri, const Vec3& p) const {
    const Vec3 e1 = vertex(tri, 1) - vertex(tri, 0), e2 = vertex(tri, 2) - vertex(tri, 0), w = p - vertex(tri, 0);
    const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2), det = d11 * d22 - d12 * d12;
    if (!(det > 0)) return {1, 0, 0};
    const double b1 = (d22 * w.dot(e1) - d12 * w.dot(e2)) / det, b2 = (d11 * w.dot(e2) - d12 * w.dot(e1)) / det;
    return {1 - b1 - b2, b1, b2};
  }
};

}  // namespace

std::unique_ptr<Shape> make_mesh(std::shared_ptr<const MeshData> mesh, std::optional<Vec3> inside_vector,
                                       const char* keyword) {
  if (mesh->triangles.empty()) fail(keyword, "has no triangles");
  const std::string problem = check_mesh(*mesh);
  if (!problem.empty()) fail(keyword, problem);
  if (inside_vector && !(inside_vector->allFinite() && inside_vector->squaredNorm() > 0))
    fail(keyword, "inside_vector must be finite and not zero, got " + vec(*inside_vector));
  return std::make_unique<MeshShape>(std::move(mesh), inside_vector, keyword);
}

std::string check_mesh(const MeshData& m) {
  if (static_cast<long long>(m.triangles.size()) > kMaxMeshElements || static_cast<long long>(m.vertices.size()) > kMaxMeshElements)
    return "more than " + std::to_string(kMaxMeshElements) + " triangles or vertices";
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    if (!m.vertices[i].allFinite()) return "vertex " + std::to_string(i) + " is not finite: " + vec(m.vertices[i]);
  for (std::size_t i = 0; i < m.normals.size(); ++i)
    if (!m.normals[i].allFinite()) return "normal " + std::to_string(i) + " is not finite: " + vec(m.normals[i]);
  for (std::size_t i = 0; i < m.uvs.size(); ++i)
    if (!m.uvs[i].allFinite()) return "uv " + std::to_string(i) + " is not finite";
  auto check = [&](const std::array<int, 3>& idx, std::size_t size, const char* what, std::size_t face) {
    for (int k : idx)
      if (k < 0 || std::size_t(k) >= size)
        return "face " + std::to_string(face) + ": " + what + " index " + std::to_string(k) + " out of range (" +
               std::to_string(size) + " " + (size == 1 ? what : std::string(what) == "vertex" ? "vertices" : what + std::string("s")) + ")";
    return std::string();
  };
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const MeshTriangle& t = m.triangles[i];
    std::string e = check(t.v, m.vertices.size(), "vertex", i);
    if (e.empty() && t.n[0] >= 0) e = check(t.n, m.normals.size(), "normal", i);
    if (e.empty() && t.uv[0] >= 0) e = check(t.uv, m.uvs.size(), "uv", i);
    if (!e.empty()) return e;
  }
  return "";
}

}  // namespace pss
