// CSG with a point set surface: the bunny (samples/data/bunny.ply, h = 0.0025) minus a box
// through its middle. Lives in the full test binary: the pss module alone does not link csg.
#include <doctest/doctest.h>

#include <algorithm>
#include <optional>
#include <random>

#include "core/object.h"
#include "core/pointcloud/load.h"
#include "core/pointcloud/normals.h"
#include "core/pss/point_set_shape.h"
#include "core/shapes/shapes.h"
#include "csg/csg_node.h"
#include "tests/pss_oracle.h"
#include "tests/test_support.h"

using namespace pss;

TEST_CASE("bunny minus a box: crossings alternate; inside() and the spans follow the implicit function and the box") {
  std::vector<std::string> warnings;
  PointCloud cloud = load_point_cloud(test::source_path("samples/data/bunny.ply"), warnings);
  if (!cloud.has_normals()) estimate_normals(cloud);
  AABB box;
  for (const Vec3& q : cloud.points) box.extend(q);
  PssParams p;
  p.h = 0.0025;
  auto bunny = std::make_shared<const PointSetShape>(std::move(cloud), p);

  // A slab through the middle of the bunny along y, 30% of its height thick, reaching past
  // its sides in x and z: the difference is two pieces with cut faces.
  const Vec3 c = box.center(), ext = box.hi - box.lo;
  const Vec3 cut_lo(box.lo.x() - 0.1, c.y() - 0.15 * ext.y(), box.lo.z() - 0.1);
  const Vec3 cut_hi(box.hi.x() + 0.1, c.y() + 0.15 * ext.y(), box.hi.z() + 0.1);
  std::vector<std::unique_ptr<Object>> children;
  children.push_back(std::make_unique<Primitive>(bunny));
  children.push_back(std::make_unique<Primitive>(std::shared_ptr<const Shape>(make_box(cut_lo, cut_hi))));
  const Primitive* bunny_prim = static_cast<const Primitive*>(children[0].get());
  const std::unique_ptr<Object> diff = make_difference(std::move(children));

  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0, 1);
  const double r = 0.5 * ext.norm() + 0.05;
  RenderContext ctx;
  CrossingList out;
  int bad_order = 0, bad_inside = 0, bad_span = 0, bad_point = 0, with_hits = 0, cut_faces = 0, probes = 0;
  for (int i = 0; i < 600; ++i) {
    const Vec3 o = c + r * Vec3(g(rng), g(rng), g(rng)).normalized();
    const Vec3 target = box.lo + Vec3(u(rng) * ext.x(), u(rng) * ext.y(), u(rng) * ext.z());
    const Ray ray{o, (target - o).normalized()};
    out.clear();
    diff->intersect(ray, 0, kInfinity, out, ctx);
    bool inside = out.inside_at_start;
    CHECK_FALSE(inside);
    bool ok = true;
    for (const Crossing& cr : out.crossings) {
      // Alternation: every crossing flips the state, entries and exits in turn.
      if (cr.inside_after == inside || cr.entering != cr.inside_after) ok = false;
      inside = cr.inside_after;
      const Vec3 x = ray.at(cr.t);
      // Bunny crossings lie outside the slab; the slab's faces inside the bunny.
      if (cr.prim == bunny_prim) {
        if (x.y() > cut_lo.y() + 1e-9 && x.y() < cut_hi.y() - 1e-9) ++bad_point;
      } else {
        ++cut_faces;
        if (std::abs(x.y() - cut_lo.y()) > 1e-9 && std::abs(x.y() - cut_hi.y()) > 1e-9) ++bad_point;
      }
    }
    if (inside) ok = false;  // the ray ends outside
    if (!ok) {
      ++bad_order;
      continue;
    }
    if (out.crossings.empty()) continue;
    ++with_hits;
    // Just before and after each crossing: the difference's inside is the bunny's (the sign
    // of its implicit function, where that is defined and trusted) outside the slab. Both
    // inside() and the state the crossing list gives must match it.
    const auto& xs = out.crossings;
    for (size_t k = 0; k < xs.size(); ++k) {
      const double gap_before = k == 0 ? kInfinity : xs[k].t - xs[k - 1].t;
      const double gap_after = k + 1 == xs.size() ? kInfinity : xs[k + 1].t - xs[k].t;
      for (const int side : {-1, 1}) {
        const double step = std::min(0.25 * p.h, (side < 0 ? gap_before : gap_after) / 3);
        const Vec3 x = ray.at(xs[k].t + side * step);
        const std::optional<bool> in_bunny = test::implicit_inside(*bunny, x, 1e-2 * p.h);
        if (!in_bunny) continue;
        const bool in_slab = (x.array() > cut_lo.array()).all() && (x.array() < cut_hi.array()).all();
        const bool expected = *in_bunny && !in_slab;
        ++probes;
        const bool listed = side < 0 ? (k == 0 ? out.inside_at_start : xs[k - 1].inside_after) : xs[k].inside_after;
        if (listed != expected) ++bad_span;
        if (diff->inside(x) != expected) ++bad_inside;
      }
    }
  }
  MESSAGE("bunny - box: rays with hits " << with_hits << ", cut-face crossings " << cut_faces << ", probes " << probes);
  CHECK(with_hits > 200);
  CHECK(cut_faces > 100);
  CHECK(probes > with_hits);
  CHECK(bad_order == 0);
  CHECK(bad_point == 0);
  CHECK(bad_span == 0);
  CHECK(bad_inside == 0);
}
