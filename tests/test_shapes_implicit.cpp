// Implicit shapes (core/shapes/implicit/): isosurface and blob. The standard property checks
// (tests/shape_checks.h), analytic radii, a brute-force march along rays, and what the
// containers and field add.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/function/builder.h"
#include "core/shapes/implicit/blob.h"
#include "core/shapes/implicit/height_field.h"
#include "core/shapes/implicit/isosurface.h"
#include "tests/shape_checks.h"

using namespace pss;
using namespace pss::test;
using fn::Op;

namespace {

// x^2 + y^2 + z^2 - r2 as a VM program.
std::shared_ptr<const Function> sphere_function(double r2) {
  ThreadContext ctx;
  FunctionBuilder b(3, ctx);
  for (int i = 0; i < 3; ++i) {
    b.load(i);
    b.op(Op::Sqr);
    if (i > 0) b.op(Op::Add);
  }
  b.constant(r2);
  b.op(Op::Sub);
  return b.finish();
}

// sqrt(x^2 + z^2) + 0.4 sin(4 y): a wavy column, not a polynomial.
std::shared_ptr<const Function> wavy_function() {
  ThreadContext ctx;
  FunctionBuilder b(3, ctx);
  b.load(0);
  b.op(Op::Sqr);
  b.load(2);
  b.op(Op::Sqr);
  b.op(Op::Add);
  b.op(Op::Sqrt);
  b.constant(4);
  b.load(1);
  b.op(Op::Mul);
  b.op(Op::Sin);
  b.constant(0.4);
  b.op(Op::Mul);
  b.op(Op::Add);
  return b.finish();
}

IsosurfaceParams fine(std::shared_ptr<const Function> f) {
  IsosurfaceParams p;
  p.function = std::move(f);
  p.accuracy = 1e-8;
  p.max_gradient = 4;
  return p;
}

}  // namespace

TEST_CASE("isosurface: a sphere function finds the analytic radius, first and second crossing") {
  const auto s = make_isosurface(fine(sphere_function(0.25)));
  const Hits h = run(*s, ray(Vec3(0, 0, -5), Vec3(0, 0, 1)));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(4.5).epsilon(1e-7));
  CHECK(h.x[1].t == doctest::Approx(5.5).epsilon(1e-7));
  CHECK(h.x[0].entering);
  CHECK(!h.x[1].entering);
  CHECK(h.x[0].normal.normalized().z() == doctest::Approx(-1).epsilon(1e-6));
  CHECK(h.x[0].surface_id == 0);
  CHECK(!h.inside);
}

TEST_CASE("isosurface: POV-Ray reports the root at the end of the last interval, within accuracy") {
  IsosurfaceParams p = fine(sphere_function(0.25));
  p.accuracy = 0.01;
  const auto s = make_isosurface(p);
  const Hits h = run(*s, ray(Vec3(0, 0, -5), Vec3(0, 0, 1)));
  REQUIRE(h.x.size() == 2);
  // Past the surface (on its far side) by less than the accuracy.
  CHECK(h.x[0].t >= 4.5);
  CHECK(h.x[0].t < 4.5 + 0.01);
  CHECK(h.x[1].t >= 5.5);
  CHECK(h.x[1].t < 5.5 + 0.01);
}

TEST_CASE("isosurface: the container cuts the solid and shows its face unless open") {
  IsosurfaceParams p = fine(sphere_function(1.2));
  p.container = Container::box(Vec3(-0.9, -0.9, -0.9), Vec3(0.9, 0.9, 0.9));
  const auto closed = make_isosurface(p);
  const Hits h = run(*closed, ray(Vec3(0, 0, -5), Vec3(0, 0, 1)));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(4.1));  // the box face z = -0.9
  CHECK(h.x[0].surface_id == 5);
  CHECK(h.x[0].surface);
  CHECK(h.x[0].normal.z() == -1);
  CHECK(h.x[1].t == doctest::Approx(5.9));
  p.open = true;
  const auto open = make_isosurface(p);
  const Hits o = run(*open, ray(Vec3(0, 0, -5), Vec3(0, 0, 1)));
  REQUIRE(o.x.size() == 2);
  CHECK(!o.x[0].surface);  // the solid still starts there, but nothing is seen
  CHECK(!o.x[1].surface);
  // Along a diagonal the ray leaves the sphere's surface inside the box: seen, from inside.
  const Hits d = run(*open, ray(Vec3(0.7, 0.7, -5), Vec3(0, 0, 1)));
  REQUIRE(d.x.size() == 2);
  CHECK(d.x[0].surface);
  CHECK(d.x[0].entering);
  CHECK(d.x[0].t == doctest::Approx(5 - std::sqrt(1.2 - 0.98)).epsilon(1e-6));
}

TEST_CASE("isosurface: a sphere container and a threshold") {
  IsosurfaceParams p = fine(sphere_function(0));
  p.threshold = 0.36;  // radius 0.6
  p.container = Container::sphere(Vec3(0, 0, 0), 2);
  const auto s = make_isosurface(p);
  const Hits h = run(*s, ray(Vec3(0, 0.3, -5), Vec3(0, 0, 1)));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(5 - std::sqrt(0.36 - 0.09)).epsilon(1e-7));
  CHECK(s->inside(Vec3(0.5, 0, 0)));
  CHECK(!s->inside(Vec3(0.7, 0, 0)));
}

TEST_CASE("isosurface: random rays agree with inside(), and secondary rays do not re-find hits") {
  IsosurfaceParams p = fine(wavy_function());
  p.threshold = 0.5;
  p.container = Container::sphere(Vec3(0, 0, 0), 0.9);
  p.accuracy = 1e-9;
  p.max_gradient = 2.8;
  const auto s = make_isosurface(p);
  PropertyOptions opt;
  opt.rays = 3000;
  const PropertyStats st = check_random_rays(*s, opt);
  CHECK(st.crossings > 400);
  CHECK(st.starts_inside > 50);
  CHECK(check_reintersection(*s, opt) > 300);
}

TEST_CASE("isosurface: crossings match a brute-force march of the function along the ray") {
  IsosurfaceParams p = fine(wavy_function());
  p.threshold = 0.5;
  p.max_gradient = 2.8;
  const auto s = make_isosurface(p);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  ThreadContext ctx;
  int compared = 0;
  for (int i = 0; i < 300; ++i) {
    const Ray r{Vec3(u(rng), u(rng), -3), Vec3(0.3 * u(rng), 0.3 * u(rng), 1)};
    const Hits h = run(*s, r);
    // The sign changes of F - threshold inside the box, at steps of 1e-4.
    std::vector<double> changes;
    double prev_t = -1;
    bool prev_in = false;
    for (double t = 0; t < 6; t += 1e-4) {
      const Vec3 q = r.at(t);
      const bool in = (q.array().abs() < 1).all() && p.function->eval(q, ctx) - p.threshold < 0;
      if (prev_t >= 0 && in != prev_in) changes.push_back(t);
      prev_t = t, prev_in = in;
    }
    INFO("ray ", i);
    REQUIRE(h.x.size() == changes.size());
    for (size_t k = 0; k < changes.size(); ++k) CHECK(std::abs(h.x[k].t - changes[k]) < 2e-4);
    compared += static_cast<int>(changes.size());
  }
  CHECK(compared > 200);
}

TEST_CASE("isosurface: the max_gradient warnings, as POV-Ray words them") {
  // Along these rays (|y| <= 0.5, z from -1 to -0.2 in the box) the steepest difference quotient
  // of x^2 + y^2 + z^2 found is 1.799.
  IsosurfaceParams p = fine(sphere_function(0.25));
  p.max_gradient = 1.1;
  p.accuracy = 0.001;
  p.where = "s.pov:1:1: warning: isosurface: ";
  const auto low = make_isosurface(p);
  for (int i = 0; i < 50; ++i) run(*low, ray(Vec3(-5, 0.02 * i - 0.5, -0.7), Vec3(1, 0, 0.1)));
  std::vector<std::string> notes;
  low->render_notes(notes);
  REQUIRE(notes.size() == 1);
  CHECK(notes[0].rfind("s.pov:1:1: warning: isosurface: the maximum gradient found was ", 0) == 0);
  CHECK(notes[0].find("but max_gradient of the isosurface was set to 1.100: the isosurface may contain holes") !=
        std::string::npos);
  p.max_gradient = 40;
  const auto high = make_isosurface(p);
  for (int i = 0; i < 50; ++i) run(*high, ray(Vec3(-5, 0.02 * i - 0.5, -0.7), Vec3(1, 0, 0.1)));
  notes.clear();
  high->render_notes(notes);
  REQUIRE(notes.size() == 1);
  CHECK(notes[0].find("was set to 40.000 (adjust max_gradient to render the isosurface faster)") != std::string::npos);
  p.max_gradient = 2.0;  // within POV-Ray's margins of the 1.80 found: no warning
  const auto right = make_isosurface(p);
  for (int i = 0; i < 50; ++i) run(*right, ray(Vec3(-5, 0.02 * i - 0.5, -0.7), Vec3(1, 0, 0.1)));
  notes.clear();
  right->render_notes(notes);
  CHECK_MESSAGE(notes.empty(), notes.at(0));
}

TEST_CASE("isosurface: bad parameters are errors") {
  IsosurfaceParams p = fine(sphere_function(0.25));
  p.accuracy = 0;
  CHECK_THROWS_WITH(make_isosurface(p), "isosurface: accuracy must be positive, got 0");
  p = fine(sphere_function(0.25));
  p.max_gradient = -1;
  CHECK_THROWS_WITH(make_isosurface(p), "isosurface: max_gradient must be positive, got -1");
  p = fine(sphere_function(0.25));
  p.accuracy = 1e-13;
  CHECK_THROWS_WITH(make_isosurface(p), "isosurface: accuracy 1e-13 is too fine for a container 3.4641 across");
}

namespace {

BlobComponent ball(const Vec3& c, double r, double s) {
  BlobComponent b;
  b.a = c, b.radius = r, b.strength = s;
  return b;
}

}  // namespace

TEST_CASE("blob: one sphere component is a sphere of POV-Ray's field radius") {
  BlobParams p;
  p.components = {ball(Vec3(0, 0, 0), 2, 1)};
  p.threshold = 0.25;  // (1 - d^2/4)^2 = 1/4 at d^2 = 2
  const auto s = make_blob(p);
  const Hits h = run(*s, ray(Vec3(0, 0, -5), Vec3(0, 0, 1)));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(5 - std::sqrt(2.0)).epsilon(1e-12));
  CHECK(h.x[1].t == doctest::Approx(5 + std::sqrt(2.0)).epsilon(1e-12));
  CHECK(h.x[0].normal.normalized().z() == doctest::Approx(-1));
  CHECK(blob_field(*s, Vec3(0, 0, 0), nullptr) == doctest::Approx(1));
}

TEST_CASE("blob: a cylinder component has hemispherical caps, a negative one dents") {
  BlobParams p;
  BlobComponent c;
  c.cylinder = true, c.a = Vec3(-1, 0, 0), c.b = Vec3(1, 0, 0), c.radius = 1, c.strength = 1;
  p.components = {c};
  p.threshold = 0.25;  // surface at distance sqrt(1/2) from the axis segment
  const double d = std::sqrt(0.5);
  const auto s = make_blob(p);
  const Hits side = run(*s, ray(Vec3(0.5, 0, -5), Vec3(0, 0, 1)));
  REQUIRE(side.x.size() == 2);
  CHECK(side.x[0].t == doctest::Approx(5 - d));
  const Hits end = run(*s, ray(Vec3(-5, 0, 0), Vec3(1, 0, 0)));
  REQUIRE(end.x.size() == 2);
  CHECK(end.x[0].t == doctest::Approx(4 - d));  // the cap's pole
  p.components.push_back(ball(Vec3(0.5, 0, -1), 0.8, -1));
  const auto dented = make_blob(p);
  const Hits h = run(*dented, ray(Vec3(0.5, 0, -5), Vec3(0, 0, 1)));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t > 5 - d + 0.05);
}

TEST_CASE("blob: random rays agree with inside() and do not re-find their hits") {
  BlobParams p;
  p.threshold = 0.4;
  BlobComponent c;
  c.cylinder = true, c.a = Vec3(-1, -0.2, 0), c.b = Vec3(0.8, 0.5, 0.3), c.radius = 0.7, c.strength = 1.5;
  BlobComponent e = ball(Vec3(0.3, 0.4, 0.1), 1, 1);
  e.xf = Transform::scale(Vec3(1.5, 0.6, 0.8)).then(Transform::rotate(Vec3(20, 30, 0)));
  p.components = {ball(Vec3(0.75, 0, 0), 1, 1), ball(Vec3(-0.375, 0.65, 0), 1, 1), c, e,
                  ball(Vec3(0, 0.3, 0.2), 0.6, -2)};
  const auto s = make_blob(p);
  PropertyOptions opt;
  opt.rays = 5000;
  const PropertyStats st = check_random_rays(*s, opt);
  CHECK(st.crossings > 400);
  CHECK(st.starts_inside > 50);
  CHECK(check_reintersection(*s, opt) > 400);
}

TEST_CASE("blob: the strongest component names the crossing (per-component textures)") {
  BlobParams p;
  p.threshold = 0.5;
  p.components = {ball(Vec3(-0.6, 0, 0), 1, 1), ball(Vec3(0.6, 0, 0), 1, 1)};
  const auto s = make_blob(p);
  CHECK(run(*s, ray(Vec3(-0.8, 0, -5), Vec3(0, 0, 1))).x.at(0).surface_id == 0);
  CHECK(run(*s, ray(Vec3(0.8, 0, -5), Vec3(0, 0, 1))).x.at(0).surface_id == 1);
}

TEST_CASE("blob: bad components are errors") {
  BlobParams p;
  p.components = {ball(Vec3(0, 0, 0), -1, 1)};
  CHECK_THROWS_WITH(make_blob(p), "blob: component 1: radius must be positive, got -1");
  p.components = {ball(Vec3(0, 0, 0), 1, 1)};
  p.threshold = 0;
  CHECK_THROWS_WITH(make_blob(p), "blob: threshold must be positive, got 0");
  BlobComponent c;
  c.cylinder = true;
  p.threshold = 1;
  p.components = {c};
  CHECK_THROWS_WITH(make_blob(p), "blob: component 1: a cylinder's ends must differ");
}

namespace {

// A 5 x 4 grid of heights h(x, z) given in grid steps.
HeightFieldParams grid(double (*h)(int, int), bool smooth = false) {
  HeightFieldParams p;
  p.columns = 5, p.rows = 4, p.smooth = smooth;
  for (int z = 0; z < p.rows; ++z)
    for (int x = 0; x < p.columns; ++x) p.heights.push_back(h(x, z));
  return p;
}

double bumpy(int x, int z) { return 0.1 + 0.15 * ((x * 7 + z * 3) % 5); }

}  // namespace

TEST_CASE("height_field: a plane of heights is hit at its height, with the cell's triangles") {
  const auto flat = make_height_field(grid([](int, int) { return 0.5; }));
  const Hits h = run(*flat, ray(Vec3(0.3, 2, 0.6), Vec3(0, -1, 0)));
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].t == doctest::Approx(1.5));
  CHECK(h.x[0].surface);
  CHECK(h.x[0].normal.normalized().y() == doctest::Approx(1));
  CHECK(h.x[1].t == doctest::Approx(2 + 1e4));  // the floor far below: a boundary with no surface
  CHECK(!h.x[1].surface);
  // A slope: h = x (in object units, x = column / 4).
  const auto slope = make_height_field(grid([](int x, int) { return x / 4.0; }));
  const Hits s = run(*slope, ray(Vec3(0.6, 2, 0.5), Vec3(0, -1, 0)));
  REQUIRE(!s.x.empty());
  CHECK(s.x[0].t == doctest::Approx(1.4));
  const Vec3 n = s.x[0].normal.normalized();
  CHECK(n.x() == doctest::Approx(-std::sqrt(0.5)));
  CHECK(n.y() == doctest::Approx(std::sqrt(0.5)));
}

TEST_CASE("height_field: random rays agree with inside(); smooth moves only the normals") {
  const auto s = make_height_field(grid(bumpy));
  PropertyOptions opt;
  opt.rays = 5000;
  opt.region = AABB{Vec3(-0.5, -1, -0.5), Vec3(1.5, 2, 1.5)};  // not the far floor
  const PropertyStats st = check_random_rays(*s, opt);
  CHECK(st.crossings > 400);
  CHECK(st.starts_inside > 30);
  CHECK(check_reintersection(*s, opt) > 300);
  // The smooth field has the same crossings; its normals are unit-free but point up.
  const auto sm = make_height_field(grid(bumpy, true));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 500; ++i) {
    const Ray r{Vec3(u(rng), 2, u(rng)), Vec3(u(rng) - 0.5, -1, u(rng) - 0.5)};
    const Hits a = run(*s, r), b = run(*sm, r);
    REQUIRE(a.x.size() == b.x.size());
    for (size_t k = 0; k < a.x.size(); ++k) {
      CHECK(a.x[k].t == b.x[k].t);
      if (a.x[k].surface && a.x[k].surface_id == 0 && a.x[k].entering) CHECK(b.x[k].normal.y() > 0);
    }
  }
}

TEST_CASE("height_field: below the water level nothing is seen") {
  HeightFieldParams p = grid([](int, int) { return 0.3; });
  p.water_level = 0.4;
  const auto s = make_height_field(p);
  const Hits h = run(*s, ray(Vec3(0.5, 2, 0.5), Vec3(0, -1, 0)));
  REQUIRE(h.x.size() == 2);
  CHECK(!h.x[0].surface);
  CHECK(h.x[0].t == doctest::Approx(1.7));
}

TEST_CASE("height_field: bad grids are errors") {
  HeightFieldParams p;
  p.columns = 1, p.rows = 5, p.heights.assign(5, 0);
  CHECK_THROWS_WITH(make_height_field(p), "height_field: needs at least 2 x 2 heights, got 1 x 5");
}
