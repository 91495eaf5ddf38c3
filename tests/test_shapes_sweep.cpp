// prism, lathe, sor, superellipsoid and text: analytic crossings of simple cases, POV-Ray's
// point-count and closing rules, and the property checks on every spline kind.
#include <doctest/doctest.h>

#include <cmath>

#include "tests/parser_test_util.h"
#include "tests/shape_checks.h"

using namespace pss;
using namespace pss::test;

namespace {

// The crossings' t along a ray, for the analytic cases.
std::vector<double> ts(const Shape& s, const Vec3& o, const Vec3& d) {
  std::vector<double> out;
  for (const LocalCrossing& c : run(s, ray(o, d)).x) out.push_back(c.t);
  return out;
}

// How many of the crossings are surfaces (an open end is only a change of the inside state).
int visible(const Shape& s, const Vec3& o, const Vec3& d) {
  int n = 0;
  for (const LocalCrossing& c : run(s, ray(o, d)).x) n += c.surface;
  return n;
}

void check_properties(const Shape& s, double scale = 1) {
  PropertyOptions opt;
  opt.rays = 4000;
  opt.scale = scale;
  const PropertyStats st = check_random_rays(s, opt);
  CHECK(st.crossings > 500);
  CHECK(st.samples_checked > 1000);
  CHECK(check_reintersection(s, opt) > 200);
}

// The error of a 3.7 scene holding `body` (line 3), named t.pss.
std::string error37(const std::string& body) { return error_of(scene37(body), "t.pss"); }

const char* const kSquare = "<-1,-1>, <1,-1>, <1,1>, <-1,1>, <-1,-1>";

}  // namespace

TEST_CASE("prism: a linear square prism's sides and caps") {
  const Scene s = load37(std::string("prism { linear_sweep linear_spline 0, 1, 5, ") + kSquare + " }");
  const Shape& p = shape_of(s);
  CHECK(std::string(p.name()) == "prism");
  const auto side = ts(p, Vec3(0, 0.5, -5), Vec3(0, 0, 1));
  REQUIRE(side.size() == 2);
  CHECK(side[0] == doctest::Approx(4));
  CHECK(side[1] == doctest::Approx(6));
  const auto caps = ts(p, Vec3(0.3, 5, 0.2), Vec3(0, -1, 0));
  REQUIRE(caps.size() == 2);
  CHECK(caps[0] == doctest::Approx(4));
  CHECK(caps[1] == doctest::Approx(5));
  CHECK(p.inside(Vec3(0.9, 0.5, -0.9)));
  CHECK(!p.inside(Vec3(1.1, 0.5, 0)));
  CHECK(!p.inside(Vec3(0, 1.1, 0)));
  CHECK((p.bounds().lo - Vec3(-1, 0, -1)).norm() < 1e-12);
  CHECK((p.bounds().hi - Vec3(1, 1, 1)).norm() < 1e-12);
}

TEST_CASE("prism: sub-shapes are holes by the even-odd rule, open drops the caps") {
  const std::string pts = std::string(kSquare) + ", <-0.5,-0.5>, <0.5,-0.5>, <0.5,0.5>, <-0.5,0.5>, <-0.5,-0.5>";
  const Scene s = load37("prism { 0, 1, 10, " + pts + " }");
  const auto x = ts(shape_of(s), Vec3(-5, 0.5, 0), Vec3(1, 0, 0));
  REQUIRE(x.size() == 4);
  CHECK(x[1] == doctest::Approx(4.5));
  CHECK(!shape_of(s).inside(Vec3(0, 0.5, 0)));
  CHECK(shape_of(s).inside(Vec3(0.75, 0.5, 0)));
  check_properties(shape_of(s));
  const Scene open = load37("prism { 0, 1, 10, " + pts + " open }");
  CHECK(ts(shape_of(open), Vec3(0.75, 5, 0), Vec3(0, -1, 0)).size() == 2);
  CHECK(visible(shape_of(open), Vec3(0.75, 5, 0), Vec3(0, -1, 0)) == 0);
  ThreadContext ctx;
  CHECK(!shape_of(open).occluded(ray(Vec3(0.75, 5, 0), Vec3(0, -1, 0)), 0, kInfinity, ctx));
  CHECK(shape_of(open).inside(Vec3(0.75, 0.5, 0)));  // the solid stays, as in POV-Ray
  check_properties(shape_of(open));
}

TEST_CASE("prism: conic_sweep scales the curve by the height") {
  const Scene s = load37(std::string("prism { conic_sweep 0.5, 1, 5, ") + kSquare + " }");
  const auto x = ts(shape_of(s), Vec3(-5, 0.75, 0), Vec3(1, 0, 0));
  REQUIRE(x.size() == 2);
  CHECK(x[0] == doctest::Approx(5 - 0.75));
  CHECK(x[1] == doctest::Approx(5 + 0.75));
  CHECK((shape_of(s).bounds().lo - Vec3(-1, 0.5, -1)).norm() < 1e-12);
  check_properties(shape_of(s));
}

TEST_CASE("prism: every spline kind passes the property checks") {
  const char* const bodies[] = {
      "quadratic_spline 0, 1, 7, <0,-1>, <1,0>, <0,1>, <-1,0>, <0,-1>, <1,0>, <0,1>",
      "cubic_spline -0.5, 1, 8, <0,-1>, <1,0>, <0,1>, <-1,0>, <0,-1>, <1,0>, <0,1>, <-1,0>",
      "bezier_spline 0, 1, 8, <0,0>, <1,0>, <1,1>, <0,1>, <0,1>, <-1,1>, <-1,0>, <0,0>",
      "conic_sweep bezier_spline 0.2, 1, 4, <0,-1>, <2,0>, <-2,0>, <0,-1>",
  };
  for (const char* body : bodies) {
    INFO(body);
    const Scene s = load37(std::string("prism { ") + body + " }");
    check_properties(shape_of(s));
  }
}

TEST_CASE("prism: POV-Ray's point rules, with located errors") {
  CHECK(error37("prism { 0, 1, 2, <0,0>, <1,0> }").find("t.pss:3:1: error: prism: with linear splines needs at least three points, got 2") != std::string::npos);
  CHECK(error37("prism { quadratic_spline 0, 1, 4, <0,0>, <1,0>, <1,1>, <0,0> }").find("at least five points") != std::string::npos);
  CHECK(error37("prism { cubic_spline 0, 1, 5, <0,0>, <1,0>, <1,1>, <0,0>, <1,0> }").find("at least six points") != std::string::npos);
  CHECK(error37("prism { bezier_spline 0, 1, 5, <0,0>, <1,0>, <1,1>, <0,0>, <1,0> }").find("four points per segment") != std::string::npos);
  CHECK(error37("prism { 0, 1, 4, <0,0>, <1,0>, <1,1> }").find("prism: 4 points declared, 3 given") != std::string::npos);
  CHECK(error37("prism { 0, 1, -3, <0,0>, <1,0>, <1,1> }").find("prism: the number of points must be in [0, 16777216], got -3") != std::string::npos);
  CHECK(error37("prism { 0, 1, 1e12, <0,0> }").find("got 1e+12") != std::string::npos);
  CHECK(error37("prism { 0, 1, 3, <0,0>, <1,0,2>, <1,1> }").find("point 2 must be a 2-d vector") != std::string::npos);
  // An open linear prism is closed with a warning; another kind left open is dropped.
  const Scene closed = load37("prism { 0, 1, 3, <0,0>, <1,0>, <1,1> }");
  REQUIRE(!closed.warnings.empty());
  CHECK(closed.warnings[0].find("linear prism not closed, closed it") != std::string::npos);
  CHECK(shape_of(closed).inside(Vec3(0.6, 0.5, 0.3)));
  const Scene dropped = load37("prism { quadratic_spline 0, 1, 5, <0,0>, <1,0>, <1,1>, <0,1>, <0.5,0.5> }");
  REQUIRE(!dropped.warnings.empty());
  CHECK(dropped.warnings[0].find("not closed, ignored") != std::string::npos);
  CHECK(ts(shape_of(dropped), Vec3(0.5, 5, 0.5), Vec3(0, -1, 0)).empty());
  CHECK(visible(shape_of(closed), Vec3(0.6, 5, 0.3), Vec3(0, -1, 0)) == 2);
}

TEST_CASE("lathe: a linear profile is a cylinder; every spline kind passes the checks") {
  const Scene s = load37("lathe { linear_spline 5, <0,0>, <1,0>, <1,1>, <0,1>, <0,0> }");
  const Shape& l = shape_of(s);
  const auto x = ts(l, Vec3(-5, 0.5, 0), Vec3(1, 0, 0));
  REQUIRE(x.size() == 2);
  CHECK(x[0] == doctest::Approx(4));
  CHECK(x[1] == doctest::Approx(6));
  const auto y = ts(l, Vec3(0.5, 5, 0), Vec3(0, -1, 0));
  REQUIRE(y.size() == 2);
  CHECK(y[0] == doctest::Approx(4));
  CHECK(l.inside(Vec3(0.6, 0.5, 0.6)));
  CHECK(!l.inside(Vec3(0.8, 0.5, 0.8)));
  check_properties(l);
  const char* const bodies[] = {
      "quadratic_spline 4, <0,-0.5>, <0,0>, <1,0.5>, <0,1>",
      "cubic_spline 7, <0,-0.1>, <0,0>, <0.8,0.2>, <0.5,0.6>, <0.9,1>, <0,1>, <0,1.1>",
      "bezier_spline 8, <0,0>, <1,0>, <1,0.5>, <0.5,0.5>, <0.5,0.5>, <0.2,1>, <0.1,1>, <0,1>",
  };
  for (const char* body : bodies) {
    INFO(body);
    check_properties(shape_of(load37(std::string("lathe { ") + body + " }")));
  }
  CHECK(error37("lathe { 3, <0,0>, <-1,0>, <0,1> }").find("lathe: point 2 has a negative radius -1") != std::string::npos);
  CHECK(error37("lathe { cubic_spline 3, <0,0>, <1,0>, <0,1> }").find("at least four points") != std::string::npos);
}

TEST_CASE("sor: a constant radius is a capped cylinder; open drops the discs") {
  const Scene s = load37("sor { 4, <1,-1>, <1,0>, <1,1>, <1,2> }");
  const Shape& c = shape_of(s);
  const auto x = ts(c, Vec3(-5, 0.5, 0), Vec3(1, 0, 0));
  REQUIRE(x.size() == 2);
  CHECK(x[0] == doctest::Approx(4));
  const auto y = ts(c, Vec3(0.5, 5, 0), Vec3(0, -1, 0));
  REQUIRE(y.size() == 2);
  CHECK(y[0] == doctest::Approx(4));
  CHECK(y[1] == doctest::Approx(5));
  check_properties(c);
  check_properties(shape_of(load37("sor { 6, <0,0>, <0.3,0>, <1,0.3>, <0.4,0.7>, <0.6,1>, <0.5,1.2> }")));
  CHECK(visible(shape_of(load37("sor { 4, <1,-1>, <1,0>, <1,1>, <1,2> open }")), Vec3(0.5, 5, 0), Vec3(0, -1, 0)) == 0);
  CHECK(error37("sor { 3, <1,0>, <1,1>, <1,2> }").find("sor: needs at least four points, got 3") != std::string::npos);
  CHECK(error37("sor { 5, <1,0>, <1,1>, <1,2>, <1,1.5>, <1,3> }").find("sor: point 4: the heights must increase") != std::string::npos);
}

TEST_CASE("superellipsoid: <1, 1> is the unit sphere; squarer ones pass the checks") {
  const Scene scene = load37("superellipsoid { <1, 1> }");
  const Shape& s = shape_of(scene);
  const auto x = ts(s, Vec3(-5, 0, 0.6), Vec3(1, 0, 0));
  REQUIRE(x.size() == 2);
  CHECK(x[0] == doctest::Approx(4.2).epsilon(1e-9));
  CHECK(x[1] == doctest::Approx(5.8).epsilon(1e-9));
  check_properties(s);
  check_properties(shape_of(load37("superellipsoid { <0.2, 0.5> }")));
  check_properties(shape_of(load37("superellipsoid { <2.5, 0.3> }")));
  CHECK(error37("superellipsoid { <0, 1> }").find("superellipsoid: e and n must be at least 0.0001, got <0, 1>") != std::string::npos);
}

TEST_CASE("text: timrom glyphs extruded along z, laid out as POV-Ray measures") {
  const Scene s = load37("text { ttf \"timrom.ttf\" \"HI\" 0.5, 0 }");
  const Shape& t = shape_of(s);
  CHECK(std::string(t.name()) == "text");
  const AABB b = t.bounds();
  CHECK(b.lo.x() == doctest::Approx(0).epsilon(1e-12));  // the first glyph starts at x = 0
  CHECK(b.lo.z() == doctest::Approx(0));
  CHECK(b.hi.z() == doctest::Approx(0.5));
  CHECK(b.hi.y() > 0.6);
  CHECK(b.hi.y() < 0.7);  // a capital of Times Roman: about 0.66 em
  // Through the H's left stem (the first inside point at mid height), along z: in at the
  // front face, out at the back.
  double stem = -1;
  for (double x = 0; x < 0.3 && stem < 0; x += 0.001)
    if (t.inside(Vec3(x, 0.3, 0.25))) stem = x + 0.002;
  REQUIRE(stem > 0);
  const auto z = ts(t, Vec3(stem, 0.3, -5), Vec3(0, 0, 1));
  REQUIRE(z.size() == 2);
  CHECK(z[0] == doctest::Approx(5));
  CHECK(z[1] == doctest::Approx(5.5));
  check_properties(t);
  // offset adds after each character: the string grows by it.
  const Scene wide = load37("text { ttf \"timrom.ttf\" \"HI\" 0.5, <0.25, 0, 0> }");
  CHECK(shape_of(wide).bounds().hi.x() == doctest::Approx(b.hi.x() + 0.25));
  const Scene bare = load37("text { ttf \"timrom\" \"HI\" 0.5, 0 }");  // ".ttf" appended, as POV-Ray does
  CHECK(shape_of(bare).bounds().hi.x() == doctest::Approx(b.hi.x()));
  CHECK(error37("text { ttf \"missing.ttf\" \"A\" 1, 0 }").find("t.pss:3:12: error: text: cannot find file \"missing.ttf\"") != std::string::npos);
  CHECK(error37("text { \"timrom.ttf\" \"A\" 1, 0 }").find("text: needs 'ttf \"font.ttf\"'") != std::string::npos);
}

TEST_CASE("sphere_sweep: a linear sweep is its spheres joined by tangent cones") {
  const Scene s = load37("sphere_sweep { linear_spline 2, <-1,0,0>, 0.5, <1,0,0>, 0.5 }");
  const Shape& c = shape_of(s);
  const auto x = ts(c, Vec3(-5, 0, 0), Vec3(1, 0, 0));
  REQUIRE(x.size() == 2);
  CHECK(x[0] == doctest::Approx(3.5));
  CHECK(x[1] == doctest::Approx(6.5));
  const auto y = ts(c, Vec3(0.3, 5, 0), Vec3(0, -1, 0));  // through the capsule's middle
  REQUIRE(y.size() == 2);
  CHECK(y[0] == doctest::Approx(4.5));
  check_properties(c);
  check_properties(shape_of(load37("sphere_sweep { linear_spline 3, <-1,0,0>, 0.2, <0,1,0>, 0.6, <1,0,0.5>, 0.3 }")));
  check_properties(shape_of(load37("sphere_sweep { b_spline 5, <-1,0,0>, 0.2, <-0.5,1,0>, 0.4, <0,0,0>, 0.3, <0.5,1,0>, 0.2, <1,0,0>, 0.3 tolerance 1e-4 }")));
  check_properties(shape_of(load37("sphere_sweep { cubic_spline 4, <-1,0,0>, 0.2, <-0.5,1,0>, 0.4, <0.5,0,0>, 0.3, <1,1,0>, 0.2 }")));
  CHECK(error37("sphere_sweep { b_spline 3, <0,0,0>, 1, <1,0,0>, 1, <2,0,0>, 1 }").find("sphere_sweep: needs at least 4 spheres, got 3") != std::string::npos);
  CHECK(error37("sphere_sweep { linear_spline 2, <0,0,0>, 1, <1,0,0>, -1 }").find("sphere 2 has radius -1") != std::string::npos);
}
