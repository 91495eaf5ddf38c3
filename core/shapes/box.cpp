// box { <corner1>, <corner2> }: any two opposite corners (POV-Ray swaps components so that
// lo <= hi). Inside strictly between the faces. surface_id = face: 0/1 = -x/+x, 2/3 = -y/+y,
// 4/5 = -z/+z. A flat box (zero size along an axis) is its one face, seen from both sides.
#include <cmath>

#include "core/shapes/shape_util.h"
#include "core/shapes/shapes.h"

namespace pss {
namespace {

using namespace shapes_detail;

class Box final : public Shape {
 public:
  Box(const Vec3& lo, const Vec3& hi) : lo_(lo), hi_(hi) {}

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext&) const override {
    // Slab method over all t (not clipped to [tmin, tmax]) so both crossings are known.
    double t_in = -kInfinity, t_out = kInfinity;
    int face_in = 0, face_out = 0;
    for (int a = 0; a < 3; ++a) {
      const double o = ray.origin[a], d = ray.dir[a];
      if (d == 0) {
        if (!(lo_[a] < o && o < hi_[a])) return false;  // parallel and outside the slab
        continue;
      }
      double t0 = (lo_[a] - o) / d, t1 = (hi_[a] - o) / d;
      int f0 = 2 * a, f1 = 2 * a + 1;
      if (d < 0) {
        std::swap(t0, t1);
        std::swap(f0, f1);
      }
      if (t0 > t_in) t_in = t0, face_in = f0;
      if (t1 < t_out) t_out = t1, face_out = f1;
    }
    auto normal_at = [](double, int face) {
      Vec3 n = Vec3::Zero();
      n[face / 2] = (face & 1) ? 1.0 : -1.0;
      return n;
    };
    if (t_in == t_out) {  // a flat box: the ray passes through it at one depth, in and out
      if (t_in > tmin && t_in < tmax) {
        out.push_back({t_in, normal_at(t_in, face_in), true, face_in});
        out.push_back({t_out, normal_at(t_out, face_out), false, face_out});
      }
      return false;
    }
    return append_span(t_in, t_out, tmin, tmax, normal_at, face_in, face_out, out);
  }

  bool inside(const Vec3& p) const override {
    return (p.array() > lo_.array()).all() && (p.array() < hi_.array()).all();
  }

  AABB bounds() const override { return {lo_, hi_}; }

  const char* name() const override { return "box"; }

  // POV-Ray's box uv: the six faces unfolded into a cross over the unit square, four faces
  // side by side in the middle third (-x, +z... as the image wraps around y) and -y, +y below
  // and above; no face is mirrored seen from outside.
  bool uv(const Vec3& p, int face, double& u, double& v) const override {
    Vec3 q;  // a flat box's flat axis has no extent to divide by
    for (int a = 0; a < 3; ++a) q[a] = hi_[a] > lo_[a] ? (p[a] - lo_[a]) / (hi_[a] - lo_[a]) : 0;
    switch (face) {
      case 0: u = q.z() / 4, v = (1 + q.y()) / 3; break;          // -x
      case 1: u = 0.75 - q.z() / 4, v = (1 + q.y()) / 3; break;   // +x
      case 2: u = 0.25 + q.x() / 4, v = q.z() / 3; break;         // -y
      case 3: u = 0.25 + q.x() / 4, v = 1 - q.z() / 3; break;     // +y
      case 4: u = 1 - q.x() / 4, v = (1 + q.y()) / 3; break;      // -z
      default: u = 0.25 + q.x() / 4, v = (1 + q.y()) / 3; break;  // +z
    }
    return true;
  }

 private:
  Vec3 lo_, hi_;
};

}  // namespace

std::unique_ptr<Shape> make_box(const Vec3& corner1, const Vec3& corner2) {
  if (!finite(corner1) || !finite(corner2))
    fail("box", "corners must be finite, got " + vec(corner1) + " and " + vec(corner2));
  const Vec3 lo = corner1.cwiseMin(corner2), hi = corner1.cwiseMax(corner2);
  // Zero size along an axis is a flat box, which POV-Ray draws (Orthographic_scene.pov's
  // backdrop, float4.pov's first frame); it has no inside.
  return std::make_unique<Box>(lo, hi);
}

std::unique_ptr<Shape> make_box(const ShapeArgs& args) { return make_box(args.vector(0), args.vector(1)); }

}  // namespace pss
