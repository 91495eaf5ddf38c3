// Mesh kernels: the BVH against testing every triangle, a closed mesh's crossings against its
// parity inside test, open triangles (never inside), smooth normals, uv, polygons.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "core/shapes/mesh/mesh_bvh.h"
#include "core/shapes/mesh/mesh_shape.h"
#include "tests/shape_checks.h"

namespace {

using namespace pss;
using pss::test::run;

// An icosphere of radius 1 (subdivided icosahedron, outward winding): a closed mesh.
std::shared_ptr<MeshData> icosphere(int subdivisions) {
  auto m = std::make_shared<MeshData>();
  const double g = (1 + std::sqrt(5.0)) / 2;
  m->vertices = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                 {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& v : m->vertices) v.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto [it, added] = mid.emplace(key, int(m->vertices.size()));
      if (added) m->vertices.push_back((m->vertices[size_t(a)] + m->vertices[size_t(b)]).normalized());
      return it->second;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& t : f) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      next.insert(next.end(), {{t[0], ab, ca}, {t[1], bc, ab}, {t[2], ca, bc}, {ab, bc, ca}});
    }
    f = std::move(next);
  }
  for (const auto& t : f) m->triangles.push_back(MeshTriangle{t});
  return m;
}

TEST_CASE("mesh BVH: all hits and any hit equal testing every triangle") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  auto m = std::make_shared<MeshData>();
  for (int i = 0; i < 3000; ++i) {  // a soup of small triangles, some overlapping
    const Vec3 c(u(rng), u(rng), u(rng));
    for (int k = 0; k < 3; ++k) m->vertices.push_back(c + 0.08 * Vec3(u(rng), u(rng), u(rng)));
    m->triangles.push_back(MeshTriangle{{3 * i, 3 * i + 1, 3 * i + 2}});
  }
  const MeshBvh bvh(*m);
  int total = 0;
  for (int r = 0; r < 2000; ++r) {
    const Ray ray{Vec3(u(rng), u(rng), u(rng)) * 2, Vec3(u(rng), u(rng), r % 5 == 0 ? 0 : u(rng)), nullptr};
    const double tmin = r % 2 ? -kInfinity : 0, tmax = r % 3 ? kInfinity : 1.5;
    std::vector<MeshHit> hits;
    bvh.all_hits(ray, tmin, tmax, hits);
    std::vector<int> got, want;
    for (const MeshHit& h : hits) got.push_back(h.triangle);
    for (size_t i = 0; i < m->triangles.size(); ++i) {
      const auto& v = m->triangles[i].v;
      const Vec3& p0 = m->vertices[size_t(v[0])];
      double t, b1, b2;
      if (intersect_triangle(ray, p0, m->vertices[size_t(v[1])] - p0, m->vertices[size_t(v[2])] - p0, t, b1, b2) &&
          t > tmin && t < tmax)
        want.push_back(int(i));
    }
    std::sort(got.begin(), got.end());
    REQUIRE(got == want);
    CHECK(bvh.any_hit(ray, tmin, tmax) == !want.empty());
    total += int(want.size());
  }
  CHECK(total > 300);  // the rays met many triangles
}

TEST_CASE("closed mesh with inside_vector: random rays agree with the parity inside test") {
  const auto shape = make_mesh(icosphere(2), Vec3(0.3, 0.7, 0.2), "mesh");
  pss::test::PropertyOptions opt;
  opt.rays = 4000;
  const pss::test::PropertyStats st = pss::test::check_random_rays(*shape, opt);
  CHECK(st.crossings > 500);
  CHECK(st.starts_inside > 100);
  CHECK(st.samples_checked > 10000);
  CHECK(shape->inside(Vec3::Zero()));
  CHECK(!shape->inside(Vec3(0, 0, 1.01)));
}

TEST_CASE("mesh with a hole and inside_vector: the stretches get POV-Ray's parity test") {
  // A unit cube without its top face (+y); inside_vector -y: the cube and the column above it
  // are inside (a ray down from there crosses the bottom once), as POV-Ray's test says.
  auto m = std::make_shared<MeshData>();
  m->vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const std::vector<std::array<int, 3>> faces = {{0, 1, 2}, {0, 2, 3}, {4, 6, 5}, {4, 7, 6}, {0, 4, 5},
                                                 {0, 5, 1}, {0, 3, 7}, {0, 7, 4}, {1, 5, 6}, {1, 6, 2}};
  for (const auto& f : faces) m->triangles.push_back(MeshTriangle{f});
  const auto shape = make_mesh(m, Vec3(0, -1, 0), "mesh");
  CHECK(shape->inside(Vec3(0.5, 0.5, 0.3)));  // (off the bottom's diagonal edge)
  CHECK(shape->inside(Vec3(0.5, 3, 0.3)));
  CHECK(!shape->inside(Vec3(0.5, -1, 0.3)));
  const test::Hits down = run(*shape, {Vec3(0.5, 3, 0.4), Vec3(0, -1, 0), nullptr});
  CHECK(down.inside);
  REQUIRE(down.x.size() == 1);
  CHECK(down.x[0].t == doctest::Approx(3));
  CHECK(!down.x[0].entering);
  CHECK(down.x[0].normal.dot(Vec3(0, -1, 0)) > 0);  // leaving: the normal points along the ray
  const test::Hits across = run(*shape, {Vec3(-1, 0.5, 0.3), Vec3(1, 0, 0), nullptr});
  CHECK(!across.inside);
  REQUIRE(across.x.size() == 2);
  CHECK(across.x[0].entering);
  CHECK(!across.x[1].entering);
}

TEST_CASE("closed mesh: a ray leaving a hit point does not see that surface again") {
  const auto shape = make_mesh(icosphere(1), Vec3(0, 0, 1), "mesh");
  const Ray in{Vec3(0.1, 0.05, -3), Vec3(0, 0, 1), nullptr};
  const test::Hits h = run(*shape, in, 1e-4);
  REQUIRE(h.x.size() == 2);
  CHECK(h.x[0].entering);
  CHECK(!h.x[1].entering);
  CHECK(h.x[0].normal.dot(in.dir) < 0);  // outward
  // From the entry point onwards (POV-Ray's 1e-4 start): inside, one crossing (the exit).
  const Ray on{in.at(h.x[0].t), in.dir, nullptr};
  const test::Hits again = run(*shape, on, 1e-4);
  CHECK(again.inside);
  REQUIRE(again.x.size() == 1);
  CHECK(again.x[0].t == doctest::Approx(h.x[1].t - h.x[0].t));
}

TEST_CASE("triangle: one crossing, never inside (an open surface)") {
  test::TestArgs a;
  a.vectors = {{0, Vec3(0, 0, 0)}, {1, Vec3(1, 0, 0)}, {2, Vec3(0, 1, 0)}};
  const auto tri = make_triangle(a);
  const test::Hits h = run(*tri, {Vec3(0.25, 0.25, -1), Vec3(0, 0, 2), nullptr});
  REQUIRE(h.x.size() == 1);
  CHECK(h.x[0].t == doctest::Approx(0.5));
  CHECK(!h.inside);
  CHECK(!h.x[0].entering);  // the inside state stays "outside"
  CHECK(h.x[0].normal.normalized().isApprox(Vec3(0, 0, 1)));
  CHECK(!tri->inside(Vec3(0.25, 0.25, 0)));
  CHECK(run(*tri, {Vec3(0.75, 0.75, -1), Vec3(0, 0, 1), nullptr}).x.empty());  // beyond the hypotenuse
  CHECK(tri->bounds().hi.isApprox(Vec3(1, 1, 0)));
}

TEST_CASE("smooth_triangle: the normal interpolates the vertex normals") {
  test::TestArgs a;
  a.vectors = {{0, Vec3(0, 0, 0)}, {1, Vec3(-1, 0, 1)}, {2, Vec3(1, 0, 0)}, {3, Vec3(1, 0, 1)},
               {4, Vec3(0, 1, 0)}, {5, Vec3(0, 1, 1)}};
  const auto tri = make_smooth_triangle(a);
  // At barycentric (0.5, 0.5, 0) between the first two vertices: (0,0,1) direction.
  const test::Hits h = run(*tri, {Vec3(0.5, 0, -1), Vec3(0, 0, 1), nullptr});
  REQUIRE(h.x.size() == 1);
  CHECK(h.x[0].normal.normalized().isApprox(Vec3(0, 0, 1)));
  const test::Hits h2 = run(*tri, {Vec3(0.1, 0.1, -1), Vec3(0, 0, 1), nullptr});
  REQUIRE(h2.x.size() == 1);
  const Vec3 want = 0.8 * Vec3(-1, 0, 1) + 0.1 * Vec3(1, 0, 1) + 0.1 * Vec3(0, 1, 1);
  CHECK(h2.x[0].normal.normalized().isApprox(want.normalized(), 1e-12));
}

TEST_CASE("mesh uv: barycentric interpolation of the corners' uv vectors") {
  auto m = std::make_shared<MeshData>();
  m->vertices = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  m->uvs = {{0, 0}, {1, 0}, {0, 1}};
  MeshTriangle t{{0, 1, 2}};
  t.uv = {0, 1, 2};
  m->triangles = {t};
  const auto shape = make_mesh(m, std::nullopt, "mesh2");
  double u = -1, v = -1;
  REQUIRE(shape->uv(Vec3(0.5, 1, 0), 0, u, v));
  CHECK(u == doctest::Approx(0.25));
  CHECK(v == doctest::Approx(0.5));
}

TEST_CASE("mesh: bad indices and values are refused with what is wrong") {
  auto m = std::make_shared<MeshData>();
  m->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m->triangles = {MeshTriangle{{0, 1, 3}}};
  CHECK_THROWS_WITH(make_mesh(m, std::nullopt, "mesh2"), "mesh2: face 0: vertex index 3 out of range (3 vertices)");
  m->triangles = {MeshTriangle{{0, 1, 2}}};
  m->vertices[1].x() = std::nan("");
  CHECK_THROWS_WITH(make_mesh(m, std::nullopt, "mesh"), "mesh: vertex 1 is not finite: <nan, 0, 0>");
  CHECK_THROWS_WITH(make_mesh(std::make_shared<MeshData>(), std::nullopt, "mesh"), "mesh: has no triangles");
}

TEST_CASE("polygon: holes by even-odd, sub-polygons closed by repeating their first point") {
  // A 2x2 square with a 1x1 hole, then a separate triangle.
  const std::vector<Vec3> pts = {{0, 0, 0},     {2, 0, 0},     {2, 2, 0},     {0, 2, 0},   {0, 0, 0},
                                 {0.5, 0.5, 0}, {1.5, 0.5, 0}, {1.5, 1.5, 0}, {0.5, 1.5, 0}, {0.5, 0.5, 0},
                                 {3, 0, 0},     {4, 0, 0},     {3.5, 1, 0}};
  const auto poly = make_polygon(pts);
  auto hits = [&](double x, double y) { return run(*poly, {Vec3(x, y, -1), Vec3(0, 0, 1), nullptr}).x.size(); };
  CHECK(hits(0.25, 0.25) == 1);  // the ring
  CHECK(hits(1, 1) == 0);        // the hole
  CHECK(hits(3.5, 0.5) == 1);    // the triangle
  CHECK(hits(2.5, 0.5) == 0);    // between them: the open last sub-polygon did not join the others
  CHECK(hits(3, 1.5) == 0);
  CHECK(!poly->inside(Vec3(0.25, 0.25, 0)));
  CHECK_THROWS_WITH(make_polygon({{0, 0, 0}, {1, 0, 0}}), "polygon: needs at least 3 points, got 2");
  CHECK_THROWS_WITH(make_polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1}}),
                    "polygon: points are not in one plane: <0, 1, 1> is off the plane of the others");
  CHECK_THROWS_WITH(make_polygon({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}), "polygon: points are all on one line (no area)");
}

}  // namespace
