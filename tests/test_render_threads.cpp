// The render loop on several threads: per-thread contexts and their scratch (point sets, CSG,
// area lights), and the point-set ball cache filled by both threads at once: the image, the
// cache and the work counts must not depend on which thread did what.
#include <doctest/doctest.h>

#include "core/parallel.h"
#include "core/pointcloud/load.h"
#include "core/pss/point_set_shape.h"
#include "core/render.h"
#include "core/shapes/shapes.h"
#include "csg/csg_node.h"
#include "tests/test_support.h"

namespace {

// ThreadSanitizer makes this scene about 14 times slower; .ci/run's TSan step (a 3-minute
// budget, build included) renders it at 12 x 9 in tiles of 3: still 12 tiles taken in
// turns by both threads on a cold cache.
// ASan+UBSan makes it about 8 times slower (113 s at 40 x 30 in .ci/run): 20 x 15 in tiles of
// 4, still 20 tiles on a cold cache.
#ifdef PSSRAY_TSAN_BUILD
constexpr int kWidth = 12, kHeight = 9, kTile = 3;
#elif defined(__SANITIZE_ADDRESS__)
constexpr int kWidth = 20, kHeight = 15, kTile = 4;
#else
constexpr int kWidth = 40, kHeight = 30, kTile = 8;
#endif

std::shared_ptr<const pss::Texture> plain(const pss::Color& c, const pss::Finish& f) {
  auto t = std::make_shared<pss::Texture>();
  t->pigment = pss::Pigment::solid(c);
  t->finish = f;
  return t;
}

std::unique_ptr<pss::Primitive> primitive(std::shared_ptr<const pss::Shape> shape, const pss::Transform& xf,
                                          std::shared_ptr<const pss::Texture> tex) {
  auto p = std::make_unique<pss::Primitive>(std::move(shape), xf);
  p->texture = std::move(tex);
  return p;
}

// Every per-thread path at once: a glass point-set bunny with a sphere cut out (CSG scratch,
// rays leaving point-set crossings, refraction), a jittered 3 x 3 area light (its sample grid
// and hashed offsets), a mirror floor (reflection). Built in code, not parsed, so that the
// TSan step of .ci/run builds no parser.
pss::Scene threads_scene() {
  using namespace pss;
  Scene scene;
  scene.globals.max_trace_level = 6;
  scene.globals.language_version = 3.7;
  scene.background.rgb = RGB(0.5, 0.6, 0.8);
  // camera { location <0, 1.4, -3.2> look_at <0, 0.7, 0> angle 40 }, POV-Ray's look_at rule
  Camera& cam = scene.camera;
  cam.location = Vec3(0, 1.4, -3.2);
  const Vec3 forward = (Vec3(0, 0.7, 0) - cam.location).normalized();
  const double right_length = cam.right.norm();
  cam.right = Vec3::UnitY().cross(forward).normalized() * right_length;
  cam.up = forward.cross(cam.right).normalized();
  cam.direction = forward * (0.5 * right_length / std::tan(20.0 * kPi / 180.0));
  cam.angle = 40;
  Light light;
  light.position = Vec3(-3, 6, -5);
  light.axis1 = Vec3(1, 0, 0);
  light.axis2 = Vec3(0, 0, 1);
  light.size1 = light.size2 = 3;
  light.jitter = true;  // its hashed sample offsets too must not depend on the thread
  light.prepare();
  scene.lights.push_back(light);

  Finish floor_finish;
  floor_finish.reflection = RGB::Constant(0.2);
  scene.objects.push_back(primitive(make_plane(Vec3::UnitY(), 0), {}, plain(Color::gray(0.6), floor_finish)));

  std::vector<std::string> warnings;
  PointCloud cloud = load_point_cloud(test::source_path("samples/data/bunny.ply"), warnings);
  auto bunny = primitive(std::make_shared<PointSetShape>(std::move(cloud), PssParams{}),
                         Transform::translate(Vec3(0.017, -0.033, 0)).then(Transform::scale(Vec3::Constant(9))),
                         nullptr);
  Finish glass;
  glass.phong = 0.6;
  glass.phong_size = 80;
  bunny->texture = plain({RGB(0.9, 0.95, 1), 0.8, 0}, glass);
  auto interior = std::make_shared<Interior>();
  interior->ior = 1.4;
  bunny->interior = interior;
  auto bite = primitive(make_sphere(Vec3(-0.4, 0.9, -0.5), 0.35), {}, plain({RGB(0.9, 0.3, 0.2), 0, 0}, Finish{}));
  bite->invert();
  std::vector<std::unique_ptr<Object>> parts;
  parts.push_back(std::move(bunny));
  parts.push_back(std::move(bite));
  scene.objects.push_back(std::make_unique<CsgNode>(CsgOp::Intersection, std::move(parts)));
  return scene;
}

pss::Image render_scene(const pss::Scene& scene, int threads, pss::RenderStats& stats) {
  pss::RenderOptions opt;
  opt.width = kWidth;
  opt.height = kHeight;
  opt.aa_threshold = 0.3;
  opt.tile_size = kTile;  // many tiles, so both threads take turns on them
  opt.threads = threads;
  return pss::render(scene, opt, stats);
}

}  // namespace

TEST_CASE("threads: 2 threads on a cold ball cache render the 1-thread image") {
  const pss::Scene scene = threads_scene();
  pss::RenderStats two_stats, one_stats;
  const pss::Image two = render_scene(scene, 2, two_stats);  // fills the cache concurrently
  const pss::Image one = render_scene(scene, 1, one_stats);  // reads what the two left
  CHECK(two_stats.threads == 2);
  CHECK(two_stats.trace.pss_cache_misses > 0);
  CHECK(two_stats.trace.shadow_rays > 0);
  CHECK(two_stats.trace.refracted_rays > 0);
  CHECK(two_stats.supersampled_pixels > 0);
  // The same rays need the same balls: the second render finds every one in the cache.
  CHECK(one_stats.trace.pss_cache_misses == 0);
  // Nothing a thread did before decides how much work a ray takes (no per-thread memory of
  // earlier rays): the same projections and hits.
  CHECK(one_stats.trace.pss_projections == two_stats.trace.pss_projections);
  CHECK(one_stats.trace.pss_hits == two_stats.trace.pss_hits);
  REQUIRE(one.color.size() == two.color.size());
  size_t differ = 0;
  for (size_t i = 0; i < one.color.size(); ++i) differ += (one.color[i] != two.color[i]).any();
  CHECK(differ == 0);
}
