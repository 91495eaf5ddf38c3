// point_set { "file" keywords }: every keyword reaches the built surface, path resolution, errors.
#include <algorithm>

#include "core/pss/point_set.h"
#include "core/pss/point_set_shape.h"
#include "parser/shape_registry.h"
#include "tests/parser_test_util.h"
#include "tests/test_support.h"

using namespace pss;
using namespace pss::test;

namespace {

const std::string kScene = source_path("tests/data/parser/ps.pss");

// The surface a one-statement scene builds (the scene keeps it alive).
const PointSetShape& surface_of(const Scene& s) {
  auto* shared = dynamic_cast<const SharedPointSet*>(&prim(s).shape());
  REQUIRE(shared != nullptr);
  return shared->surface();
}

Scene load_cloud(const std::string& keywords) {
  return load_scene_string(scene37("point_set { \"../pointcloud/sphere_ascii.ply\" " + keywords + " }\n"), kScene);
}

// One entry per point_set keyword: a non-default value, and whether the built surface shows it.
struct KeywordCase {
  const char* word;
  const char* text;
  bool (*reached)(const PointSetShape& with, const PointSetShape& without);
};

bool normals_changed(const PointSetShape& a, const PointSetShape& b) {
  REQUIRE(a.cloud().normals.size() == b.cloud().normals.size());
  double worst = 0;
  for (size_t i = 0; i < a.cloud().normals.size(); ++i)
    worst = std::max(worst, (a.cloud().normals[i] - b.cloud().normals[i]).norm());
  return worst > 1e-3;
}

const KeywordCase kKeywordCases[] = {
    {"feature_size", "feature_size 0.6", [](const PointSetShape& s, const PointSetShape& d) {
       return s.params().h == 0.6 && d.params().h != 0.6;
     }},
    {"sphere_radius", "sphere_radius 0.8", [](const PointSetShape& s, const PointSetShape& d) {
       return s.params().ball_radius == 0.8 && d.params().ball_radius == 0.75;
     }},
    {"precision", "precision 1e-5", [](const PointSetShape& s, const PointSetShape& d) {
       return s.params().precision == 1e-5 && d.params().precision == 1e-6;
     }},
    {"projection", "projection apss", [](const PointSetShape& s, const PointSetShape& d) {
       return s.params().projection == ProjectionKind::apss && d.params().projection == ProjectionKind::mls;
     }},
    {"weight", "weight wendland", [](const PointSetShape& s, const PointSetShape& d) {
       return s.params().weight == WeightKind::wendland && d.params().weight == WeightKind::gaussian;
     }},
    // The file's normals are exactly radial; PCA normals of 50 scattered points are not.
    {"normals", "normals estimate", [](const PointSetShape& s, const PointSetShape& d) {
       return normals_changed(s, d);
     }},
};

}  // namespace

TEST_CASE("parser point_set: every keyword reaches the shape") {
  const Scene plain = load_cloud("");
  const PointSetShape& defaults = surface_of(plain);
  for (const KeywordCase& k : kKeywordCases) {
    CAPTURE(k.text);
    const Scene s = load_cloud(k.text);
    CHECK(&surface_of(s) != &defaults);
    CHECK(k.reached(surface_of(s), defaults));
  }
  // normals file keeps the file's normals: the same surface as the default.
  const Scene file = load_cloud("normals file");
  CHECK_FALSE(normals_changed(surface_of(file), defaults));
  // Every keyword the registry gives point_set has a case above.
  const ShapeEntry* entry = find_shape("point_set");
  REQUIRE(entry != nullptr);
  for (const KeywordArg& kw : entry->keywords) {
    bool covered = false;
    for (const KeywordCase& k : kKeywordCases) covered |= std::string(k.word) == kw.word;
    CHECK_MESSAGE(covered, "point_set keyword '" << kw.word << "' has no case in kKeywordCases");
  }
}

TEST_CASE("parser point_set: file relative to the scene, then the +L folders; transforms apply") {
  Scene s = load_cloud("translate <0, 1, 0> pigment { rgb 1 }");
  REQUIRE(s.objects.size() == 1);
  CHECK(std::string(prim(s).shape().name()) == "point_set");
  CHECK(prim(s).transform().point(Vec3::Zero()).isApprox(Vec3(0, 1, 0)));
  CHECK(surface_of(s).cloud().points.size() == 50);
  ParseOptions opt;
  opt.include_paths.push_back(source_path("tests/data/pointcloud"));
  Scene t = load_scene_string(scene37("point_set { \"sphere_ascii.ply\" }\n"), kScene, opt);
  CHECK(surface_of(t).cloud().points.size() == 50);
}

TEST_CASE("parser point_set: errors name the object's location") {
  const std::string scene = source_path("tests/data/parser/ps.pss");
  const std::string e = error_of(scene37("point_set { \"missing.ply\" }\n"), scene);
  CHECK(e.rfind(scene + ":3:13: error: point_set: cannot find file \"missing.ply\"", 0) == 0);  // at the string
  const std::string f =
      error_of(scene37("point_set { \"../pointcloud/sphere_ascii.ply\" projection foo }\n"), scene);
  CHECK(f.rfind(scene + ":3:1: error: point_set: projection must be mls or apss, got foo", 0) == 0);
}
