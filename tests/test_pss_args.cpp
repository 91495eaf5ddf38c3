// make_point_set: keywords, defaults, validation messages, normals handling.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "core/pss/point_set.h"
#include "core/pss/point_set_shape.h"
#include "tests/pss_test_clouds.h"
#include "tests/test_support.h"

using namespace pss;

namespace {

class FakeArgs : public ShapeArgs {
 public:
  std::string file;
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> words;
  mutable std::vector<std::string> warnings;

  double number(int) const override { throw ShapeError("no number"); }
  Vec3 vector(int) const override { throw ShapeError("no vector"); }
  std::vector<double> coefficients(int) const override { throw ShapeError("no list"); }
  std::string string(int index) const override {
    if (index != 0) throw ShapeError("no string");
    return file;
  }
  bool flag(const std::string&) const override { return false; }
  std::optional<double> keyword_number(const std::string& k) const override {
    auto it = numbers.find(k);
    return it == numbers.end() ? std::nullopt : std::optional<double>(it->second);
  }
  std::optional<std::string> keyword_word(const std::string& k) const override {
    auto it = words.find(k);
    return it == words.end() ? std::nullopt : std::optional<std::string>(it->second);
  }
  std::string resolve_path(const std::string& path) const override {
    if (!std::filesystem::exists(path)) throw ShapeError("file not found: " + path);
    return path;
  }
  void warn(const std::string& m) const override { warnings.push_back(m); }
};

// The level-4 icosphere written as XYZ text, with or without normals (inward: negated).
std::string write_ico(bool normals, double sign = 1.0) {
  const std::string path =
      test::temp_path(normals ? (sign > 0 ? "ico_n.xyz" : "ico_inward.xyz") : "ico.xyz");
  std::ofstream f(path);
  f.precision(17);
  const PointCloud c = test::icosphere(4);
  for (size_t i = 0; i < c.points.size(); ++i) {
    f << c.points[i].x() << ' ' << c.points[i].y() << ' ' << c.points[i].z();
    if (normals) f << ' ' << sign * c.normals[i].x() << ' ' << sign * c.normals[i].y() << ' ' << sign * c.normals[i].z();
    f << '\n';
  }
  return path;
}

// A flat 10 x 10 grid at z = 0, spacing 0.1, normals +z (an open scan); diagonal 0.9 sqrt 2.
std::string write_grid() {
  const std::string path = test::temp_path("grid.xyz");
  std::ofstream f(path);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) f << 0.1 * i << ' ' << 0.1 * j << " 0 0 0 1\n";
  return path;
}

const PointSetShape* surface_of(const std::unique_ptr<Shape>& shape) {
  auto* shared = dynamic_cast<const SharedPointSet*>(shape.get());
  return shared ? &shared->surface() : nullptr;
}

std::string error_of(const FakeArgs& a) {
  try {
    make_point_set(a);
  } catch (const ShapeError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("point_set defaults: h = 2.5 x spacing, Br 0.75 h, epsilon 1e-6 h, mls") {
  FakeArgs a;
  a.file = write_ico(true);
  auto shape = make_point_set(a);
  const PointSetShape* ps = surface_of(shape);
  REQUIRE(ps);
  CHECK(std::string(ps->name()) == "point_set");
  CHECK(ps->cloud().points.size() == 2562);
  CHECK(ps->params().h == doctest::Approx(2.5 * ps->tree().mean_spacing()));
  CHECK(ps->params().ball_radius == 0.75);
  CHECK(ps->params().eps() == doctest::Approx(1e-6 * ps->params().h));
  CHECK(ps->params().projection == ProjectionKind::mls);
  CHECK(a.warnings.empty());
  ThreadContext ctx;
  std::vector<LocalCrossing> out;
  CHECK_FALSE(ps->intersect({Vec3(-3, 0.1, 0), Vec3(1, 0, 0)}, 0, kInfinity, out, ctx));
  CHECK(out.size() == 2);
  CHECK(ps->inside(Vec3(0.1, 0.2, 0.3)));
  CHECK_FALSE(ps->inside(Vec3(1.1, 0.2, 0.3)));
}

TEST_CASE("point_set keywords are read and validated") {
  FakeArgs a;
  a.file = write_ico(true);
  a.numbers = {{"feature_size", 0.2}, {"sphere_radius", 0.9}, {"precision", 1e-8}};
  a.words = {{"projection", "apss"}, {"normals", "file"}};
  auto shape = make_point_set(a);
  const PointSetShape* ps = surface_of(shape);
  REQUIRE(ps);
  CHECK(ps->params().h == 0.2);
  CHECK(ps->params().ball_radius == 0.9);
  CHECK(ps->params().eps() == doctest::Approx(2e-9));
  CHECK(ps->params().projection == ProjectionKind::apss);

  FakeArgs b;
  b.file = a.file;
  b.numbers = {{"sphere_radius", 0.3}};
  CHECK(error_of(b) == "sphere_radius must lie in (0.5, 1], got 0.3");
  b.numbers = {{"sphere_radius", 0.5}};
  CHECK(error_of(b) == "sphere_radius must lie in (0.5, 1], got 0.5");
  b.numbers = {{"feature_size", -1}};
  CHECK(error_of(b) == "feature_size must be positive, got -1");
  b.numbers = {{"precision", 0}};
  CHECK(error_of(b) == "precision must lie in (0, 0.1], got 0");
  b.numbers = {};
  b.words = {{"projection", "rbf"}};
  CHECK(error_of(b) == "projection must be mls or apss, got rbf");
  b.words = {{"normals", "guess"}};
  CHECK(error_of(b) == "normals must be file or estimate, got guess");
  b.words = {{"weight", "box"}};
  CHECK(error_of(b) == "weight must be gaussian or wendland, got box");
}

TEST_CASE("point_set normals: file needs them, estimate makes them, default falls back") {
  FakeArgs a;
  a.file = write_ico(false);
  a.words = {{"normals", "file"}};
  CHECK(error_of(a) == "normals file: " + a.file + " has no normals (use normals estimate)");

  FakeArgs b;
  b.file = a.file;  // default: no normals in the file, so estimate, with a warning
  auto shape = make_point_set(b);
  REQUIRE(b.warnings.size() == 1);
  CHECK(b.warnings[0] == b.file + " has no normals: estimating them");
  const PointSetShape* ps = surface_of(shape);
  REQUIRE(ps);
  // Estimated normals are oriented outward: the solid is the ball, not its complement.
  CHECK(ps->inside(Vec3(0.2, -0.1, 0.3)));
  CHECK_FALSE(ps->inside(Vec3(1.3, 0, 0)));

  FakeArgs c;
  c.file = write_ico(true);
  c.numbers = {{"feature_size", 0.02}};  // far below the spacing of ~0.075
  make_point_set(c);
  REQUIRE(c.warnings.size() == 1);
  CHECK(c.warnings[0].find("feature_size 0.02 is below 1.5 x the point spacing") == 0);
}

TEST_CASE("point_set: a missing file is a ShapeError") {
  FakeArgs a;
  a.file = "/nonexistent/cloud.ply";
  CHECK(error_of(a) == "file not found: /nonexistent/cloud.ply");
}

TEST_CASE("point_set feature_size larger than the cloud is an error, not an N^2 hang") {
  FakeArgs a;
  a.file = write_grid();
  a.numbers = {{"feature_size", 1e9}};
  CHECK(error_of(a) == "feature_size 1e+09 is larger than the point cloud itself (diagonal 1.27279): every point "
                       "would be in every neighbourhood; give it in " + a.file +
                       "'s units, about 2.5 x the point spacing, or leave it out for that default");
  a.numbers = {{"feature_size", 1.2}};  // just under the diagonal: legal, with the warning
  a.warnings.clear();
  auto shape = make_point_set(a);
  const PointSetShape* ps = surface_of(shape);
  REQUIRE(ps);
  CHECK(ps->params().h == 1.2);
  CHECK(ps->params().open_surface);  // the grid's normals all face +z
  REQUIRE(a.warnings.size() == 2);
  CHECK(a.warnings[0] == a.file + ": its normals do not enclose a volume (mean normal length 1): rendered as an "
                                  "open surface, not a solid");
  CHECK(a.warnings[1] == "feature_size 1.2 is over 10 x the point spacing 0.1: the surface will be blurred and slow");
}

TEST_CASE("point_set: a closed cloud with inward normals is flipped, with a warning") {
  FakeArgs a;
  a.file = write_ico(true, -1.0);
  auto shape = make_point_set(a);
  REQUIRE(a.warnings.size() == 1);
  CHECK(a.warnings[0] == a.file + ": its normals point inward; flipped them");
  const PointSetShape* ps = surface_of(shape);
  REQUIRE(ps);
  CHECK(ps->inside(Vec3(0.2, -0.1, 0.3)));
  CHECK_FALSE(ps->inside(Vec3(1.3, 0, 0)));
}

TEST_CASE("identical point_set statements share one surface and its cache; other options do not") {
  FakeArgs a;
  a.file = write_ico(false);  // no normals: estimated, with a warning
  auto first = make_point_set(a);
  auto second = make_point_set(a);
  REQUIRE(surface_of(first));
  CHECK(surface_of(first) == surface_of(second));
  // Each statement reports the surface's warning (at its own location, in the parser).
  REQUIRE(a.warnings.size() == 2);
  CHECK(a.warnings[0] == a.warnings[1]);
  // One ball cache: what a ray through the first fills, the second reuses.
  const Ray ray{Vec3(-3, 0.1, 0.05), Vec3(1, 0, 0)};
  ThreadContext c1, c2;
  std::vector<LocalCrossing> o1, o2;
  first->intersect(ray, 0, kInfinity, o1, c1);
  second->intersect(ray, 0, kInfinity, o2, c2);
  CHECK(c1.stats.pss_cache_misses > 0);
  CHECK(c2.stats.pss_cache_misses == 0);
  REQUIRE(o1.size() == 2);
  REQUIRE(o2.size() == 2);
  CHECK(o1[0].t == o2[0].t);

  FakeArgs b = a;
  b.numbers = {{"precision", 1e-5}};
  CHECK(surface_of(make_point_set(b)) != surface_of(first));
  // A file changed on disk is loaded again.
  {
    std::ofstream f(a.file, std::ios::app);
    f << "0 0 1.001\n";
  }
  auto third = make_point_set(a);
  CHECK(surface_of(third) != surface_of(first));
  CHECK(surface_of(third)->cloud().points.size() == surface_of(first)->cloud().points.size() + 1);
}
