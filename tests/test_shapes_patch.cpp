// bicubic_patch (POV-Ray's pieces as smooth triangles), ovus (spheres joined by a lemon band)
// and flat boxes: analytic cases, the property checks, the parser's errors.
#include <doctest/doctest.h>

#include <cmath>

#include "core/shapes/mesh/bicubic_patch.h"
#include "core/shapes/shapes.h"
#include "core/shapes/sweep/sweep_shapes.h"
#include "tests/parser_test_util.h"
#include "tests/shape_checks.h"

using namespace pss;
using namespace pss::test;

namespace {

// The located message of a 3.7 scene holding `body` (line 3), without the source line under it.
std::string error37_line(const std::string& body) {
  const std::string e = error_of(scene37(body), "t.pss");
  return e.substr(0, e.find('\n'));
}

// POV-Ray's documented patch (corners pulled up and down).
BicubicPatchSpec documented_patch() {
  const double z[16] = {2, 0, 0, -2, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, -2};
  BicubicPatchSpec s;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) s.points[size_t(4 * i + j)] = Vec3(j, i, z[4 * i + j]);
  return s;
}

// A plane patch: point (i, j) at <j, i, 0>, so P(u, v) = <3 v, 3 u, 0>.
BicubicPatchSpec plane_patch() {
  BicubicPatchSpec s;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) s.points[size_t(4 * i + j)] = Vec3(j, i, 0);
  return s;
}

const char* const kDocPoints =
    "<0,0,2>, <1,0,0>, <2,0,0>, <3,0,-2>, <0,1,0>, <1,1,0>, <2,1,0>, <3,1,0>, "
    "<0,2,0>, <1,2,0>, <2,2,0>, <3,2,0>, <0,3,2>, <1,3,0>, <2,3,0>, <3,3,-2>";

}  // namespace

TEST_CASE("bicubic_patch: flatness 0 makes 2^u_steps x 2^v_steps pieces, vertices on the patch") {
  BicubicPatchSpec s = documented_patch();
  s.u_steps = 2;
  s.v_steps = 3;
  const auto mesh = tessellate_bicubic_patch(s);
  CHECK(mesh->triangles.size() == 2u * 4 * 8);
  CHECK(mesh->vertices.size() == 5u * 9);  // shared by (u, v)
  for (size_t k = 0; k < mesh->vertices.size(); ++k) {
    const double v = mesh->uvs[k].x(), u = mesh->uvs[k].y();  // POV-Ray's uv square: v first
    Vec3 p, n;
    bicubic_patch_point(s.points, u, v, p, n);
    CHECK((mesh->vertices[k] - p).norm() < 1e-12);
    CHECK((mesh->normals[k] - n).norm() < 1e-12);
    CHECK(n.norm() == doctest::Approx(1));
  }
  // The corners are the control points 1, 4, 13 and 16.
  Vec3 p, n;
  bicubic_patch_point(s.points, 1, 0, p, n);
  CHECK((p - s.points[12]).norm() < 1e-15);
  // Where both tangents vanish POV-Ray's normal is <1, 0, 0>.
  BicubicPatchSpec pinched = plane_patch();
  pinched.points[1] = pinched.points[4] = pinched.points[0];
  bicubic_patch_point(pinched.points, 0, 0, p, n);
  CHECK(n == Vec3(1, 0, 0));
}

TEST_CASE("bicubic_patch: a plane is flat at once; flatness is measured in world space") {
  BicubicPatchSpec s = plane_patch();
  s.u_steps = s.v_steps = 4;
  s.flatness = 0.01;
  CHECK(tessellate_bicubic_patch(s)->triangles.size() == 2);
  // The curved patch stops early where it is flat enough: fewer pieces than the full grid,
  // and more when the object is scaled up (POV-Ray subdivides after transforming).
  BicubicPatchSpec c = documented_patch();
  c.u_steps = c.v_steps = 4;
  c.flatness = 0.1;
  const size_t own = tessellate_bicubic_patch(c)->triangles.size();
  CHECK(own < 2u * 256);
  c.world = 4 * Eigen::Matrix3d::Identity();
  const size_t scaled = tessellate_bicubic_patch(c)->triangles.size();
  CHECK(scaled > own);
  CHECK(scaled <= 2u * 256);
}

TEST_CASE("bicubic_patch: hits, uv and normals on a plane patch; nothing is inside") {
  BicubicPatchSpec s = plane_patch();
  s.u_steps = s.v_steps = 1;
  const auto patch = make_bicubic_patch(s);
  CHECK(std::string(patch->name()) == "bicubic_patch");
  const Hits h = run(*patch, ray(Vec3(0.6, 2.4, -5), Vec3(0, 0, 1)));
  REQUIRE(h.x.size() == 1);
  CHECK(h.x[0].t == doctest::Approx(5));
  CHECK_FALSE(h.inside);
  CHECK(std::abs(h.x[0].normal.normalized().z()) == doctest::Approx(1));
  double u = 0, v = 0;
  REQUIRE(patch->uv(Vec3(0.6, 2.4, 0), h.x[0].surface_id, u, v));
  CHECK(u == doctest::Approx(0.2));  // POV-Ray's u runs along the patch's v: x / 3
  CHECK(v == doctest::Approx(0.8));
  CHECK_FALSE(patch->inside(Vec3(1, 1, 0)));
  CHECK(run(*patch, ray(Vec3(3.5, 1, -5), Vec3(0, 0, 1))).x.empty());
  // uv_vectors map POV-Ray's uv square bilinearly.
  s.uv_corners = {Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 0), Eigen::Vector2d(2, 1), Eigen::Vector2d(0, 1)};
  const auto mapped = make_bicubic_patch(s);
  REQUIRE(mapped->uv(Vec3(0.6, 2.4, 0), h.x[0].surface_id, u, v));
  CHECK(u == doctest::Approx(0.4));
  CHECK(v == doctest::Approx(0.8));
}

TEST_CASE("bicubic_patch: hits lie on the patch, re-intersection misses, normals near the exact ones") {
  BicubicPatchSpec s = documented_patch();
  s.u_steps = s.v_steps = 5;
  const auto patch = make_bicubic_patch(s);
  PropertyOptions opt;
  opt.rays = 3000;
  opt.closed = false;
  opt.scale = 3;
  CHECK(check_reintersection(*patch, opt) > 200);
  // Rays along -z over the patch's square hit it once, near the exact surface point.
  int checked = 0;
  for (int a = 1; a < 20; ++a)
    for (int b = 1; b < 20; ++b) {
      const double u = a / 20.0, v = b / 20.0;
      Vec3 p, n;
      bicubic_patch_point(s.points, u, v, p, n);
      const Hits h = run(*patch, ray(Vec3(p.x(), p.y(), 10), Vec3(0, 0, -1)));
      // One hit, or the same one from each triangle at a shared edge or vertex.
      REQUIRE(!h.x.empty());
      for (const LocalCrossing& c : h.x) CHECK(c.t == doctest::Approx(h.x[0].t).epsilon(1e-12));
      CHECK(std::abs(10 - h.x[0].t - p.z()) < 1e-2);  // 32 x 32 pieces: chord error (h^2 z'' / 8 ~ 5e-3)
      CHECK(std::abs(h.x[0].normal.normalized().dot(n)) > 0.999);
      ++checked;
    }
  CHECK(checked == 361);
}

TEST_CASE("bicubic_patch: the scene syntax, with located errors") {
  const Scene s = load37(std::string("bicubic_patch { type 1 flatness 0.01 u_steps 4 v_steps 4, ") + kDocPoints + " }");
  CHECK(std::string(shape_of(s).name()) == "bicubic_patch");
  // No commas: a bare '<' after a keyword's value begins the first point, as POV-Ray reads it.
  const Scene bare = load37(std::string("bicubic_patch { type 0 u_steps 2 v_steps 2 ") + kDocPoints + " }");
  CHECK(run(shape_of(bare), ray(Vec3(1.3, 1.1, 5), Vec3(0, 0, -1))).x.size() == 1);
  const Scene uv = load37(std::string("bicubic_patch { type 1 uv_vectors <0,0>, <1,0>, <1,1>, <0,1> ") + kDocPoints + " }");
  CHECK(std::string(shape_of(uv).name()) == "bicubic_patch");
  const Scene old_type = load37(std::string("bicubic_patch { type 3 ") + kDocPoints + " }");
  REQUIRE(!old_type.warnings.empty());
  CHECK(old_type.warnings[0].find("bicubic_patch: patch type 3 is no longer supported, using type 1") != std::string::npos);
  CHECK(error37_line(std::string("bicubic_patch { u_steps 3 ") + kDocPoints + " }") ==
        "t.pss:3:1: error: bicubic_patch: needs its type: 'type 0' or 'type 1'");
  CHECK(error37_line(std::string("bicubic_patch { type 1 u_steps 1e9 ") + kDocPoints + " }") ==
        "t.pss:3:1: error: bicubic_patch: u_steps must be from 0 to 10, got 1e+09");
  CHECK(error37_line(std::string("bicubic_patch { type 1 v_steps -3 ") + kDocPoints + " }") ==
        "t.pss:3:1: error: bicubic_patch: v_steps must be from 0 to 10, got -3");
  CHECK(error37_line(std::string("bicubic_patch { type -1 ") + kDocPoints + " }") ==
        "t.pss:3:1: error: bicubic_patch: type must be 0 or 1, got -1");
  CHECK(error37_line("bicubic_patch { type 1 <0,0,0>, <1,0,0>, <2,0,0> }") ==
        "t.pss:3:1: error: bicubic_patch: needs 16 control points, got 3 values");
  CHECK(error37_line(std::string("bicubic_patch { type 1 uv_vectors <0,0>, <1,0>, <1,1>, <0,1,0> ") + kDocPoints + " }") ==
        "t.pss:3:1: error: bicubic_patch: uv_vectors 4 must be a 2-D vector <u, v>");
  CHECK(error37_line("bicubic_patch { type 1 <0,0,0>, <1,0,0>, <2,0,0>, <3,0,0>, <0,1,0>, <1,1,0>, <2,1,0>, <3,1,0>, "
                "<0,2,0>, <1,2,0>, <2,2,0>, <3,2,0>, <0,3,0>, <1,3,0>, <2,3,0>, 7 }") ==
        "t.pss:3:1: error: bicubic_patch: control point 16 must be a 3-D vector, got a number");
}

TEST_CASE("ovus: the two spheres and the lemon band, analytically") {
  TestArgs a;
  a.numbers = {{0, 1.0}, {1, 0.5}};
  const auto egg = make_ovus(a);
  CHECK(std::string(egg->name()) == "ovus");
  // Along the axis: the bottom sphere's south pole and the top sphere's north pole.
  Hits h = run(*egg, ray(Vec3(0, -5, 0), Vec3(0, 1, 0)));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(4));
  CHECK(h.x[1].t == doctest::Approx(6.5));
  // At y = 0 the bottom sphere (the band starts at y = 1/8 for radii 1 and 1/2).
  h = run(*egg, ray(Vec3(-5, 0, 0), Vec3(1, 0, 0)));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(4));
  // In the band: the lemon (circle of radius 2 centred at <-h, v>), v = -1/8, h = sqrt(63)/8.
  const double y = 0.8, hh = std::sqrt(63.0) / 8, rho = std::sqrt(4 - (y + 0.125) * (y + 0.125)) - hh;
  h = run(*egg, ray(Vec3(-5, y, 0), Vec3(1, 0, 0)));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(5 - rho));
  CHECK(h.x[0].surface_id == 2);
  CHECK(egg->inside(Vec3(0, 1.4, 0)));
  CHECK_FALSE(egg->inside(Vec3(0.7, 1.2, 0)));
}

TEST_CASE("ovus: every ratio passes the property checks") {
  for (const double top : {0.1, 0.5, 1.0, 1.2, 1.5, 1.9}) {
    INFO("top radius ", top);
    TestArgs a;
    a.numbers = {{0, 1.0}, {1, top}};
    const auto egg = make_ovus(a);
    PropertyOptions opt;
    opt.rays = 4000;
    opt.scale = 2;
    const PropertyStats st = check_random_rays(*egg, opt);
    CHECK(st.crossings > 500);
    CHECK(st.samples_checked > 1000);
    CHECK(check_reintersection(*egg, opt) > 200);
  }
}

TEST_CASE("ovus: POV-Ray's sphere for a top radius twice the bottom or more; located errors") {
  const Scene big = load37("ovus { 1, 2.5 }");
  REQUIRE(!big.warnings.empty());
  CHECK(big.warnings[0].find("ovus: top radius 2.5 is at least twice the bottom radius 1: a sphere of radius 2.5 at <0, 1, 0>") !=
        std::string::npos);
  CHECK(std::string(shape_of(big).name()) == "sphere");
  CHECK(shape_of(big).inside(Vec3(0, 3.4, 0)));
  CHECK(std::string(shape_of(load37("ovus { 1, 0 }")).name()) == "sphere");
  CHECK(error37_line("ovus { -1, 1 }") == "t.pss:3:1: error: ovus: both radii must be positive, got -1 and 1");
  CHECK(error37_line("ovus { 0, 0 }") == "t.pss:3:1: error: ovus: both radii are 0 (no surface)");
  CHECK(error37_line("ovus { 1 }").find("t.pss:3:") == 0);
}

TEST_CASE("flat box: a rectangle entered and left at one t; nothing inside; CSG keeps its cross-section") {
  const auto flat = make_box(Vec3(0, 0, 0), Vec3(1, 0, 1));  // zero size along y
  Hits h = run(*flat, ray(Vec3(0.5, 3, 0.5), Vec3(0, -1, 0)));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == 3);
  CHECK(h.x[1].t == 3);
  CHECK(h.x[0].entering);
  CHECK_FALSE(h.x[1].entering);
  CHECK(h.x[0].normal.y() > 0);  // the face towards the ray
  CHECK_FALSE(h.inside);
  CHECK_FALSE(flat->inside(Vec3(0.5, 0, 0.5)));
  CHECK(run(*flat, ray(Vec3(1.5, 3, 0.5), Vec3(0, -1, 0))).x.empty());
  CHECK(run(*flat, ray(Vec3(-1, 0.5, 0.5), Vec3(1, 0, 0))).x.empty());  // beside the plane
  double u = -1, v = -1;
  CHECK(flat->uv(Vec3(0.5, 0, 0.5), 3, u, v));
  CHECK(std::isfinite(u));
  // intersection { box { <-2, -2, 0>, <2, 2, 0> } sphere { 0, 1 } }: the disc where the
  // rectangle is inside the sphere, as POV-Ray shows it.
  const Scene s = load37("intersection { box { <-2, -2, 0>, <2, 2, 0> } sphere { 0, 1 } }");
  RenderContext ctx;
  CrossingList out;
  csg(s).intersect({Vec3(0.5, 0.2, -5), Vec3(0, 0, 1)}, 1e-9, kInfinity, out, ctx);
  REQUIRE(out.crossings.size() == 2);
  CHECK(out.crossings[0].t == doctest::Approx(5));
  out.crossings.clear();
  csg(s).intersect({Vec3(1.5, 0.2, -5), Vec3(0, 0, 1)}, 1e-9, kInfinity, out, ctx);
  CHECK(out.crossings.empty());  // outside the sphere
}
