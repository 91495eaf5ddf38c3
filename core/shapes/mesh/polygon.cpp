// polygon { N, points }: POV-Ray's rules. The points lie in one plane; a point equal to the
// first point of the sub-polygon being read closes it (the next starts another); a last
// sub-polygon left open is closed. A point of the plane is on the polygon when a ray from it
// in the plane crosses the edges of all sub-polygons an odd number of times (holes, even-odd).
// Infinitely thin, not a solid: its crossings leave the inside state unchanged.
#include <cmath>

#include "core/shapes/mesh/mesh_shape.h"
#include "core/shapes/shape_util.h"

namespace pss {

namespace {

using namespace shapes_detail;
using Vec2 = Eigen::Vector2d;

class Polygon final : public Shape {
 public:
  Polygon(std::vector<std::pair<Vec2, Vec2>> edges, const Vec3& origin, const Vec3& normal, int drop, AABB box)
      : edges_(std::move(edges)), origin_(origin), normal_(normal), drop_(drop), box_(box) {}

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext&) const override {
    const double fd = normal_.dot(ray.dir);
    if (fd == 0) return false;
    const double t = normal_.dot(origin_ - ray.origin) / fd;
    if (t > tmin && t < tmax && covers(ray.at(t))) out.push_back({t, normal_, false, 0});
    return false;
  }

  bool occluded(const Ray& ray, double tmin, double tmax, ThreadContext&) const override {
    const double fd = normal_.dot(ray.dir);
    if (fd == 0) return false;
    const double t = normal_.dot(origin_ - ray.origin) / fd;
    return t > tmin && t < tmax && covers(ray.at(t));
  }

  bool inside(const Vec3&) const override { return false; }
  AABB bounds() const override { return box_; }
  const char* name() const override { return "polygon"; }

 private:
  std::vector<std::pair<Vec2, Vec2>> edges_;  // in the plane, the dropped axis removed
  Vec3 origin_, normal_;
  int drop_;
  AABB box_;

  Vec2 project(const Vec3& p) const {
    return drop_ == 0 ? Vec2(p.y(), p.z()) : drop_ == 1 ? Vec2(p.x(), p.z()) : Vec2(p.x(), p.y());
  }

  // Even-odd: edges crossed by the ray from q towards +u.
  bool covers(const Vec3& p) const {
    const Vec2 q = project(p);
    bool odd = false;
    for (const auto& [a, b] : edges_) {
      if ((a.y() > q.y()) == (b.y() > q.y())) continue;
      const double x = a.x() + (q.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      if (x > q.x()) odd = !odd;
    }
    return odd;
  }
};

// The plane of the first three points not on one line (POV-Ray's choice): its unit normal, or
// zero when all points are on one line.
Vec3 plane_normal(const std::vector<Vec3>& points) {
  AABB box;
  for (const Vec3& p : points) box.extend(p);
  const double size = (box.hi - box.lo).norm();
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (points[i] == points[0]) continue;
    // The line through points 0 and i: the first point off it gives the plane, else all are on it.
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      const Vec3 n = (points[i] - points[0]).cross(points[j] - points[0]);
      if (n.norm() > 1e-12 * size * size) return n.normalized();
    }
    break;
  }
  return Vec3::Zero();
}

}  // namespace

std::unique_ptr<Shape> make_polygon(const std::vector<Vec3>& points) {
  if (points.size() < 3) fail("polygon", "needs at least 3 points, got " + std::to_string(points.size()));
  std::vector<std::vector<Vec3>> loops;
  std::vector<Vec3> loop;
  AABB box;
  for (const Vec3& p : points) {
    if (!finite(p)) fail("polygon", "point " + vec(p) + " is not finite");
    box.extend(p);
    if (loop.size() > 1 && p == loop.front()) {
      loops.push_back(std::move(loop));
      loop.clear();
      continue;
    }
    loop.push_back(p);
  }
  if (loop.size() > 1) loops.push_back(std::move(loop));
  const Vec3 unit = plane_normal(points);
  if (!(unit.norm() > 0)) fail("polygon", "points are all on one line (no area)");
  const double size = (box.hi - box.lo).norm();
  for (const Vec3& p : points)
    if (std::abs(unit.dot(p - points[0])) > 1e-6 * size)
      fail("polygon", "points are not in one plane: " + vec(p) + " is off the plane of the others");
  int drop = 0;
  unit.cwiseAbs().maxCoeff(&drop);
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> edges;
  auto project = [drop](const Vec3& p) {
    return drop == 0 ? Eigen::Vector2d(p.y(), p.z()) : drop == 1 ? Eigen::Vector2d(p.x(), p.z()) : Eigen::Vector2d(p.x(), p.y());
  };
  for (const auto& l : loops)
    for (std::size_t i = 0; i < l.size(); ++i) edges.emplace_back(project(l[i]), project(l[(i + 1) % l.size()]));
  return std::make_unique<Polygon>(std::move(edges), points[0], unit, drop, box);
}

}  // namespace pss
