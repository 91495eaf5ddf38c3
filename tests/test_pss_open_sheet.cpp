// An open scan (a flat sheet, all normals one way) is seen from both sides, like POV-Ray's
// disc: from its back the first crossing is an exit, and the ray starts "inside".
#include <doctest/doctest.h>

#include "core/pss/point_set_shape.h"

using namespace pss;

namespace {

// 10 x 10 grid at z = 0, spacing 0.1, normals +z.
const PointSetShape& sheet() {
  static std::unique_ptr<PointSetShape> s;
  if (!s) {
    PointCloud cloud;
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j) {
        cloud.points.emplace_back(0.1 * i, 0.1 * j, 0);
        cloud.normals.emplace_back(0, 0, 1);
      }
    PssParams p;
    p.h = 0.25;
    p.open_surface = true;  // what make_point_set sets for this cloud (mean normal length 1)
    s = std::make_unique<PointSetShape>(std::move(cloud), p);
  }
  return *s;
}

}  // namespace

TEST_CASE("open sheet: hit from the front and from the back, from outside the box") {
  ThreadContext ctx;
  std::vector<LocalCrossing> out;
  SUBCASE("front (+z, along the normals' side): an entry, starting outside") {
    CHECK_FALSE(sheet().intersect({Vec3(0.45, 0.45, 2), Vec3(0, 0, -1)}, 0, kInfinity, out, ctx));
    REQUIRE(out.size() == 1);
    CHECK(out[0].entering);
    CHECK(out[0].t == doctest::Approx(2).epsilon(1e-6));
    CHECK(out[0].normal.normalized().z() == doctest::Approx(1).epsilon(1e-6));
  }
  SUBCASE("back (-z): an exit, starting inside (behind the sheet)") {
    CHECK(sheet().intersect({Vec3(0.45, 0.45, -2), Vec3(0, 0, 1)}, 0, kInfinity, out, ctx));
    REQUIRE(out.size() == 1);
    CHECK_FALSE(out[0].entering);
    CHECK(out[0].t == doctest::Approx(2).epsilon(1e-6));
    CHECK(out[0].normal.normalized().z() == doctest::Approx(1).epsilon(1e-6));
  }
  SUBCASE("a ray past the sheet's edge finds nothing from either side") {
    CHECK_FALSE(sheet().intersect({Vec3(3, 0.45, -2), Vec3(0, 0, 1)}, 0, kInfinity, out, ctx));
    CHECK_FALSE(sheet().intersect({Vec3(3, 0.45, 2), Vec3(0, 0, -1)}, 0, kInfinity, out, ctx));
    CHECK(out.empty());
  }
  SUBCASE("shadow rays are blocked from both sides") {
    CHECK(sheet().occluded({Vec3(0.45, 0.45, -2), Vec3(0, 0, 1)}, 0, 10, ctx));
    CHECK(sheet().occluded({Vec3(0.45, 0.45, 2), Vec3(0, 0, -1)}, 0, 10, ctx));
  }
}
