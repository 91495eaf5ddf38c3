// Normal::perturb against hand-computed gradients of analytic patterns and against POV-Ray
// 3.7's own figures: N.L read back (16-bit, linear) from renders of a white plane z = 0 seen
// head-on, lit from <1,0,-1> far away, ambient 0, diffuse 1, with `normal { gradient x ... }`
// at the point <0.5,-0.5,0>.
#include <doctest/doctest.h>

#include <cmath>

#include "core/texture/normal.h"
#include "tests/texture_pattern_support.h"

using namespace pss;

namespace {

// value = fractional part of x: POV-Ray's `gradient x` (for x > 0, no wave shaping).
class FracX final : public PatternFunction {
 public:
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    return p.x() - std::floor(p.x());
  }
};

// value = a.p + b: a linear field with a known gradient.
class Linear final : public PatternFunction {
 public:
  explicit Linear(Vec3 a) : a_(a) {}
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    return a_.dot(p) + 0.25;
  }

 private:
  Vec3 a_;
};

// Two entries, by the sign of x.
class SignX final : public PatternFunction {
 public:
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    return p.x() < 0 ? 0 : 1;
  }
  int list_size() const override { return 2; }
};

// A pattern with its own normal formula: tilts the normal by amount along +y.
class OwnFormula final : public PatternFunction {
 public:
  double value(const Vec3&, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override { return 0; }
  bool perturb_normal(const Vec3&, const PatternModifiers&, double amount, Vec3& n, ThreadContext&) const override {
    n += amount * Vec3(0, 1, 0);
    return true;
  }
};

std::shared_ptr<Normal> pattern_normal(std::shared_ptr<const PatternFunction> fn, double amount,
                                       const Transform& space = {}) {
  auto n = std::make_shared<Normal>();
  PatternModifiers m;
  m.space = space;
  n->pattern = Pattern(std::move(fn), m);
  n->amount = amount;
  return n;
}

PatternPoint at_point(const Vec3& p) {
  PatternPoint at;
  at.p = p;
  return at;
}

const Vec3 kFacing(0, 0, -1);  // the plane's normal turned to the camera
const Vec3 kLight = Vec3(1, 0, -1).normalized();
const Vec3 kPoint(0.5, -0.5, 0);

double lit(const Normal& n, const Vec3& p = kPoint) {
  ThreadContext ctx;
  return n.perturb(kFacing, at_point(p), ctx).dot(kLight);
}

}  // namespace

TEST_CASE("normal: a linear pattern tilts the normal by -(2/15) amount grad, unit length") {
  ThreadContext ctx;
  const Vec3 a(0.7, -0.3, 0.2);
  for (double amount : {0.5, 1.0, 3.0}) {
    auto nrm = pattern_normal(std::make_shared<Linear>(a), amount);
    const Vec3 got = nrm->perturb(kFacing, at_point(Vec3(0.3, 0.1, -0.4)), ctx);
    const Vec3 want = (kFacing - (2.0 / 15.0) * amount * a).normalized();
    CHECK((got - want).norm() < 1e-7);
    CHECK(got.norm() == doctest::Approx(1.0).epsilon(1e-12));
  }
}

TEST_CASE("normal: amount 0 leaves the normal as it is") {
  ThreadContext ctx;
  auto nrm = pattern_normal(std::make_shared<Linear>(Vec3(1, 2, 3)), 0.0);
  const Vec3 n = Vec3(0.3, -0.4, 0.5).normalized();
  CHECK((nrm->perturb(n, at_point(Vec3(1, 1, 1)), ctx) - n).norm() == 0.0);
}

TEST_CASE("normal: POV-Ray's gradient x figures (amount, bump size, accuracy)") {
  // POV-Ray: no normal 0.707107; gradient x 1 0.607446; 0.5 0.658503; 3 0.393927.
  CHECK(lit(*pattern_normal(std::make_shared<FracX>(), 1.0)) == doctest::Approx(0.607446).epsilon(3e-5));
  CHECK(lit(*pattern_normal(std::make_shared<FracX>(), 0.5)) == doctest::Approx(0.658503).epsilon(3e-5));
  CHECK(lit(*pattern_normal(std::make_shared<FracX>(), 3.0)) == doctest::Approx(0.393927).epsilon(3e-5));
  // The accuracy is the sampling radius: at pattern x = 0.99, 0.02 reaches the wrap at 1
  // (POV-Ray 0.793042), 0.005 does not (0.607446); translate 0.60 with 0.1: 0.607446, 0.2: 0.885359.
  auto near_wrap = [](double shift, double accuracy) {
    auto n = pattern_normal(std::make_shared<FracX>(), 1.0, Transform::translate(Vec3(shift, 0, 0)));
    n->accuracy = accuracy;
    return lit(*n);
  };
  CHECK(near_wrap(0.51, 0.02) == doctest::Approx(0.793042).epsilon(3e-5));
  CHECK(near_wrap(0.51, 0.005) == doctest::Approx(0.607446).epsilon(3e-5));
  CHECK(near_wrap(0.51, 0.1) == doctest::Approx(0.962722).epsilon(3e-5));
  CHECK(near_wrap(0.60, 0.1) == doctest::Approx(0.607446).epsilon(3e-5));
  CHECK(near_wrap(0.60, 0.2) == doctest::Approx(0.885359).epsilon(3e-5));
}

TEST_CASE("normal: POV-Ray's scaled patterns, with and without no_bump_scale") {
  struct Case {
    Vec3 scale;
    bool no_bump_scale;
    double povray;
  };
  const Case cases[] = {{{2, 2, 2}, false, 0.607446}, {{2, 2, 2}, true, 0.658503},
                        {{2, 1, 1}, false, 0.658503}, {{2, 1, 1}, true, 0.658503},
                        {{1, 1, 2}, false, 0.501030}, {{1, 1, 2}, true, 0.607446},
                        {{1, 2, 1}, false, 0.607446}, {{1, 2, 1}, true, 0.607446}};
  for (const Case& c : cases) {
    CAPTURE(c.scale.transpose());
    CAPTURE(c.no_bump_scale);
    auto n = pattern_normal(std::make_shared<FracX>(), 1.0, Transform::scale(c.scale));
    n->no_bump_scale = c.no_bump_scale;
    CHECK(lit(*n) == doctest::Approx(c.povray).epsilon(3e-5));
  }
}

TEST_CASE("normal: POV-Ray's slope_map (Hermite, slopes per entry interval)") {
  auto with_map = [](std::vector<std::pair<double, Eigen::Vector2d>> entries) {
    auto n = pattern_normal(std::make_shared<FracX>(), 1.0, Transform::translate(Vec3(0.25, 0, 0)));
    for (auto& [v, e] : entries) n->slopes.entries.push_back({v, e});
    return lit(*n);
  };
  CHECK(with_map({{0, {0, 1}}, {0.5, {0, 1}}}) == doctest::Approx(0.794018).epsilon(3e-5));
  CHECK(with_map({{0, {0.3, 0}}, {0.5, {0.3, 1}}}) == doctest::Approx(0.750744).epsilon(3e-5));
}

TEST_CASE("normal: list entries, normal_map blends, average, own formulas") {
  ThreadContext ctx;
  auto flat = pattern_normal(std::make_shared<Linear>(Vec3::Zero()), 1.0);
  auto tilted = pattern_normal(std::make_shared<Linear>(Vec3(1, 0, 0)), 3.0);  // values stay in (0, 1)
  const Vec3 t = (kFacing - 0.4 * Vec3::UnitX()).normalized();

  Normal list;
  list.kind = Normal::Kind::List;
  list.pattern = Pattern(std::make_shared<SignX>(), {});
  list.list = {flat, tilted};
  CHECK((list.perturb(kFacing, at_point(Vec3(-1, 0, 0)), ctx) - kFacing).norm() < 1e-7);
  CHECK((list.perturb(kFacing, at_point(Vec3(1, 0, 0)), ctx) - t).norm() < 1e-7);

  Normal map;
  map.kind = Normal::Kind::NormalMap;
  map.pattern = Pattern(std::make_shared<FracX>(), {});
  map.normals.entries = {{0.0, flat}, {1.0, tilted}};
  const Vec3 half = (0.75 * kFacing + 0.25 * t).normalized();  // at x = 0.25
  CHECK((map.perturb(kFacing, at_point(Vec3(0.25, 0, 0)), ctx) - half).norm() < 1e-7);

  Normal avg;
  avg.kind = Normal::Kind::Average;
  avg.normals.entries = {{3.0, flat}, {1.0, tilted}};
  CHECK((avg.perturb(kFacing, at_point(Vec3(0.25, 0, 0)), ctx) - half).norm() < 1e-7);

  auto own = pattern_normal(std::make_shared<OwnFormula>(), 0.5);
  CHECK((own->perturb(kFacing, at_point(kPoint), ctx) - Vec3(0, 0.5, -1).normalized()).norm() < 1e-7);
}

// The patterns with a formula of their own (bumps, dents, wrinkles, ripples, waves, facets) get
// the normal in pattern space and add their bump vector there; Normal::perturb brings the
// result back by the normal transform once. So the transformed pattern's normal at p is the
// untransformed pattern's normal at A^-1 p, fed the normal A^T n and carried back by A^-T.
TEST_CASE("normal: own-formula patterns are transformed once (scaled <1, 1, 3>, rotated z 90)") {
  ThreadContext ctx;
  const Vec3 n = Vec3(0.3, -0.5, -0.8).normalized();
  const Vec3 p(0.37, 0.61, 1.9);
  // scale <1, 1, 3>: A = diag(1, 1, 3), A^T = A, A^-T = diag(1, 1, 1/3), A^-1 p = <x, y, z/3>.
  const Eigen::Matrix3d stretch = Vec3(1, 1, 3).asDiagonal();
  const Eigen::Matrix3d stretch_inv_t = Vec3(1, 1, 1.0 / 3).asDiagonal();
  // rotate z*90 sends x to y and y to -x: A = R, A^T = A^-1 = R^T, A^-T = R.
  Eigen::Matrix3d turn;
  turn << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  REQUIRE((Transform::rotate(Vec3(0, 0, 90)).matrix().topLeftCorner<3, 3>() - turn).norm() < 1e-12);
  struct Case {
    Transform space;
    Eigen::Matrix3d a, a_inv_t;
    Vec3 pattern_p;
  };
  const Case cases[] = {{Transform::scale(Vec3(1, 1, 3)), stretch, stretch_inv_t, Vec3(0.37, 0.61, 1.9 / 3)},
                        {Transform::rotate(Vec3(0, 0, 90)), turn, turn, Vec3(0.61, -0.37, 1.9)}};
  for (const std::string keyword : {"bumps", "dents", "wrinkles", "ripples", "waves", "facets"}) {
    for (const Case& c : cases) {
      CAPTURE(keyword);
      Normal plain, moved;
      plain.amount = moved.amount = 0.8;
      plain.pattern = test::make_test_pattern(keyword, {});
      PatternModifiers m;
      m.space = c.space;
      moved.pattern = test::make_test_pattern(keyword, {}, m);
      const Vec3 plain_n = plain.perturb((c.a.transpose() * n).normalized(), at_point(c.pattern_p), ctx);
      REQUIRE((plain_n - (c.a.transpose() * n).normalized()).norm() > 1e-3);  // it does tilt
      const Vec3 expected = (c.a_inv_t * plain_n).normalized();
      CHECK((moved.perturb(n, at_point(p), ctx) - expected).norm() < 1e-9);
    }
  }
}
