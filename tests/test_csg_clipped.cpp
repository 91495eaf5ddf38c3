// clipped_by and bounded_by (csg/clipped.h) on analytic shapes: which crossings remain and
// whether they are surfaces, inside tests, CSG over a clipped object, and bounded_by's cull.
#include <doctest/doctest.h>

#include <vector>

#include "core/shapes/shapes.h"
#include "csg/clipped.h"
#include "csg/csg_node.h"

using namespace pss;

namespace {

std::unique_ptr<Object> prim(std::unique_ptr<Shape> s) { return std::make_unique<Primitive>(std::move(s)); }

// The unit sphere clipped by plane { y, 0 } (inside: y < 0): its lower cup, open at the top.
std::unique_ptr<Object> lower_half_sphere() {
  std::vector<std::unique_ptr<Object>> clips;
  clips.push_back(prim(make_plane(Vec3(0, 1, 0), 0)));
  return std::make_unique<ClippedObject>(prim(make_sphere(Vec3::Zero(), 1)), std::move(clips));
}

struct X {
  double t;
  bool entering, surface;
};

std::vector<X> cross(const Object& o, const Ray& r, double tmin = 0, double tmax = kInfinity) {
  RenderContext ctx;
  CrossingList l;
  o.intersect(r, tmin, tmax, l, ctx);
  std::vector<X> v;
  for (const Crossing& c : l.crossings) v.push_back({c.t, c.entering, c.surface});
  return v;
}

}  // namespace

TEST_CASE("clipped_by: the object's crossings inside the clip remain, the clip adds no surface") {
  auto cup = lower_half_sphere();
  // Below the cut: both sphere crossings, at x = -sqrt(0.75) and +sqrt(0.75).
  auto v = cross(*cup, Ray{Vec3(-2, -0.5, 0), Vec3(1, 0, 0)});
  REQUIRE(v.size() == 2);
  CHECK(v[0].t == doctest::Approx(2 - std::sqrt(0.75)));
  CHECK((v[0].entering && v[0].surface && !v[1].entering && v[1].surface));
  // Above the cut: nothing.
  CHECK(cross(*cup, Ray{Vec3(-2, 0.5, 0), Vec3(1, 0, 0)}).empty());
  // Upward through the middle: the sphere's entry at y = -1, then the cut at y = 0 where the
  // solid ends without a surface; the sphere's exit at y = 1 is gone.
  v = cross(*cup, Ray{Vec3(0, -2, 0), Vec3(0, 1, 0)});
  REQUIRE(v.size() == 2);
  CHECK(v[0].t == doctest::Approx(1));
  CHECK((v[0].entering && v[0].surface));
  CHECK(v[1].t == doctest::Approx(2));
  CHECK((!v[1].entering && !v[1].surface));
  // Downward from above: the first surface is the inside of the bowl at y = -1.
  v = cross(*cup, Ray{Vec3(0, 2, 0), Vec3(0, -1, 0)});
  REQUIRE(v.size() == 2);
  CHECK((!v[0].surface && v[0].t == doctest::Approx(2)));
  CHECK((v[1].surface && !v[1].entering && v[1].t == doctest::Approx(3)));
  CHECK(cup->inside(Vec3(0, -0.5, 0)));
  CHECK_FALSE(cup->inside(Vec3(0, 0.5, 0)));
  CHECK(cup->bounds().hi.y() == doctest::Approx(1));  // the plane's bounds are infinite
}

TEST_CASE("clipped_by: an enclosing intersection sees the solid end at the clip") {
  // intersection { clipped cup sphere, box { <-2,-0.5,-2>, <2,2,2> } } along +y at x = 0:
  // the solid is -0.5 < y < 0; the top at y = 0 is the clip's (no surface), the bottom the box's.
  std::vector<std::unique_ptr<Object>> kids;
  kids.push_back(lower_half_sphere());
  kids.push_back(prim(make_box(Vec3(-2, -0.5, -2), Vec3(2, 2, 2))));
  CsgNode node(CsgOp::Intersection, std::move(kids));
  const auto v = cross(node, Ray{Vec3(0, -2, 0), Vec3(0, 1, 0)});
  REQUIRE(v.size() == 2);
  CHECK((v[0].t == doctest::Approx(1.5) && v[0].entering && v[0].surface));
  CHECK((v[1].t == doctest::Approx(2) && !v[1].entering && !v[1].surface));
  CHECK_FALSE(node.inside(Vec3(0, 0.5, 0)));
  CHECK(node.inside(Vec3(0, -0.25, 0)));
}

TEST_CASE("clipped_by: shadow queries see only surfaces") {
  auto cup = lower_half_sphere();
  RenderContext ctx;
  // Through the open top and out through the bowl: a surface at y = -1.
  CHECK(cup->occludes(Ray{Vec3(0, 2, 0), Vec3(0, -1, 0)}, 0, 10, ctx));
  // Ending before the bowl: only the clip's boundary lies on the segment.
  CHECK_FALSE(cup->occludes(Ray{Vec3(0, 2, 0), Vec3(0, -1, 0)}, 0, 2.5, ctx));
}

TEST_CASE("bounded_by: rays that miss the bound skip the object, rays that meet it see all of it") {
  std::vector<std::unique_ptr<Object>> bound;
  bound.push_back(prim(make_sphere(Vec3::Zero(), 0.9)));
  BoundedObject b(prim(make_box(Vec3(-1, -1, -1), Vec3(1, 1, 1))), std::move(bound));
  // Meets the bounding sphere: the box's own crossings at x = -1 and 1, beyond the sphere.
  auto v = cross(b, Ray{Vec3(-3, 0, 0), Vec3(1, 0, 0)});
  REQUIRE(v.size() == 2);
  CHECK(v[0].t == doctest::Approx(2));
  CHECK(v[1].t == doctest::Approx(4));
  // Through a corner of the box outside the sphere: nothing.
  CHECK(cross(b, Ray{Vec3(-3, 0.95, 0.95), Vec3(1, 0, 0)}).empty());
  RenderContext ctx;
  CHECK_FALSE(b.occludes(Ray{Vec3(-3, 0.95, 0.95), Vec3(1, 0, 0)}, 0, 10, ctx));
  CHECK(b.occludes(Ray{Vec3(-3, 0, 0), Vec3(1, 0, 0)}, 0, 10, ctx));
  CHECK(b.bounds().hi.x() == doctest::Approx(0.9));
}

TEST_CASE("bounded_by: nearest is the first surface crossing of intersect(), behind the same cull") {
  // A box bounded by a smaller sphere, and a clipped cup sphere inside it (the object's own
  // nearest is the intersect() path there), over a fan of rays through, past and beside both.
  std::vector<std::unique_ptr<Object>> bound;
  bound.push_back(prim(make_sphere(Vec3::Zero(), 0.9)));
  BoundedObject box(prim(make_box(Vec3(-1, -1, -1), Vec3(1, 1, 1))), std::move(bound));
  std::vector<std::unique_ptr<Object>> bound2;
  bound2.push_back(prim(make_sphere(Vec3(0, -0.3, 0), 0.8)));
  BoundedObject cup(lower_half_sphere(), std::move(bound2));
  RenderContext ctx;
  int hits = 0, misses = 0;
  for (const BoundedObject* b : {&box, &cup}) {
    for (int i = 0; i <= 40; ++i) {
      for (int j = 0; j <= 8; ++j) {
        const Ray ray{Vec3(-3, -1.2 + 0.06 * i, -0.4 + 0.1 * j), Vec3(1, 0.1 * (j - 4), 0.05 * (i - 20)).normalized()};
        for (const double tmax : {kInfinity, 2.5}) {
          Crossing got, want;
          const bool found = b->nearest(ray, 1e-4, tmax, RaySight::All, got, ctx);
          const bool expected = b->Object::nearest(ray, 1e-4, tmax, RaySight::All, want, ctx);  // from intersect()
          REQUIRE(found == expected);
          if (!found) {
            ++misses;
            continue;
          }
          ++hits;
          CHECK(got.t == want.t);
          CHECK(got.entering == want.entering);
          CHECK(got.normal == want.normal);
          CHECK(got.surface);
        }
      }
    }
  }
  CHECK(hits > 100);  // both answers occur
  CHECK(misses > 100);
  // A ray that meets the box but not the bounding sphere sees nothing.
  Crossing c;
  CHECK_FALSE(box.nearest(Ray{Vec3(-3, 0.95, 0.95), Vec3(1, 0, 0)}, 0, 10, RaySight::All, c, ctx));
  CHECK(box.nearest(Ray{Vec3(-3, 0, 0), Vec3(1, 0, 0)}, 0, 10, RaySight::All, c, ctx));
  CHECK(c.t == doctest::Approx(2));
}
