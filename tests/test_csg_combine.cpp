// CSG by crossing-list sweeps, against POV-Ray's semantics (csg/combine.h).
#include <doctest/doctest.h>

#include <optional>
#include <random>
#include <vector>

#include "core/shapes/shapes.h"
#include "csg/combine.h"
#include "csg/csg_node.h"

using namespace pss;

namespace {

// A list of spans [a0,b0], [a1,b1]... starting outside, with entries and exits alternating.
CrossingList spans(std::initializer_list<std::pair<double, double>> s, const Primitive* tag = nullptr) {
  CrossingList l;
  for (auto [a, b] : s) {
    l.crossings.push_back({a, Vec3::UnitX(), tag, true, 0, true});
    l.crossings.push_back({b, Vec3::UnitX(), tag, false, 0, false});
  }
  return l;
}

std::vector<std::pair<double, bool>> flat(const CrossingList& l) {
  std::vector<std::pair<double, bool>> v;
  for (const auto& c : l.crossings) v.push_back({c.t, c.entering});
  return v;
}

CrossingList run(CsgOp op, std::vector<CrossingList> lists) {
  std::vector<const CrossingList*> ptrs;
  for (auto& l : lists) ptrs.push_back(&l);
  CrossingList out;
  CombineScratch scratch;
  combine_crossings(op, ptrs, out, scratch);
  return out;
}

using V = std::vector<std::pair<double, bool>>;

// An axis-aligned slab along x, for testing CsgNode with real geometry: inside lo < x < hi.
class Slab final : public Shape {
 public:
  Slab(double lo, double hi) : lo_(lo), hi_(hi) {}
  bool intersect(const Ray& r, double tmin, double tmax, std::vector<LocalCrossing>& out, ThreadContext&) const override {
    if (r.dir.x() != 0) {
      double t0 = (lo_ - r.origin.x()) / r.dir.x(), t1 = (hi_ - r.origin.x()) / r.dir.x();
      const bool forward = r.dir.x() > 0;
      if (!forward) std::swap(t0, t1);
      if (t0 > tmin && t0 < tmax) out.push_back({t0, Vec3(forward ? -1 : 1, 0, 0), true});
      if (t1 > tmin && t1 < tmax) out.push_back({t1, Vec3(forward ? 1 : -1, 0, 0), false});
    }
    return inside(r.at(tmin));
  }
  bool inside(const Vec3& p) const override { return p.x() > lo_ && p.x() < hi_; }
  AABB bounds() const override { return {Vec3(lo_, -1e3, -1e3), Vec3(hi_, 1e3, 1e3)}; }
  const char* name() const override { return "slab"; }

 private:
  double lo_, hi_;
};

std::unique_ptr<Object> slab(double lo, double hi) { return std::make_unique<Primitive>(std::make_unique<Slab>(lo, hi)); }

}  // namespace

TEST_CASE("union keeps every crossing, including internal surfaces") {
  const auto out = run(CsgOp::Union, {spans({{1, 3}}), spans({{2, 4}})});
  CHECK(flat(out) == V{{1, true}, {2, true}, {3, false}, {4, false}});
  CHECK_FALSE(out.inside_at_start);
}

TEST_CASE("merge drops crossings inside another child") {
  const auto out = run(CsgOp::Merge, {spans({{1, 3}}), spans({{2, 4}})});
  CHECK(flat(out) == V{{1, true}, {4, false}});
}

TEST_CASE("intersection keeps crossings inside all other children") {
  const auto out = run(CsgOp::Intersection, {spans({{1, 3}}), spans({{2, 4}}), spans({{0, 5}})});
  CHECK(flat(out) == V{{2, true}, {3, false}});
}

TEST_CASE("a union's internal surfaces do not end its inside state") {
  const auto u = run(CsgOp::Union, {spans({{1, 3}}), spans({{2, 4}})});
  CHECK(u.inside_after(1));  // after t = 2 (entering B while inside A)
  CHECK(u.inside_after(2));  // after t = 3 (leaving A, still inside B)
  CHECK_FALSE(u.inside_after(3));
  // Intersected with [3.5, 5]: the part [3.5, 4] survives.
  const auto i = run(CsgOp::Intersection, {u, spans({{3.5, 5}})});
  CHECK(flat(i) == V{{3.5, true}, {4, false}});
}

TEST_CASE("disjoint intersection is empty") {
  const auto out = run(CsgOp::Intersection, {spans({{1, 2}}), spans({{3, 4}})});
  CHECK(out.crossings.empty());
  CHECK_FALSE(out.inside_at_start);
}

TEST_CASE("start states combine: a ray starting inside both children") {
  CrossingList a, b;
  a.inside_at_start = true;
  a.crossings.push_back({2, Vec3::UnitX(), nullptr, false, 0, false});
  b.inside_at_start = true;
  b.crossings.push_back({3, Vec3::UnitX(), nullptr, false, 0, false});
  CHECK(run(CsgOp::Intersection, {a, b}).inside_at_start);
  CHECK(flat(run(CsgOp::Intersection, {a, b})) == V{{2, false}});
  CHECK(flat(run(CsgOp::Merge, {a, b})) == V{{3, false}});
}

TEST_CASE("coincident surfaces: points on a sibling's surface are outside it (strict)") {
  // Two spans sharing the face at t = 2: POV-Ray's strict inside test drops both crossings
  // there in an intersection and keeps both in a merge.
  const auto inter = run(CsgOp::Intersection, {spans({{1, 2}}), spans({{2, 3}})});
  CHECK(inter.crossings.empty());
  const auto merged = run(CsgOp::Merge, {spans({{1, 2}}), spans({{2, 3}})});
  CHECK(flat(merged) == V{{1, true}, {2, false}, {2, true}, {3, false}});
}

TEST_CASE("difference is intersection with the inverted rest") {
  std::vector<std::unique_ptr<Object>> kids;
  kids.push_back(slab(0, 10));
  kids.push_back(slab(3, 5));
  const auto diff = make_difference(std::move(kids));
  RenderContext ctx;
  CrossingList out;
  diff->intersect({Vec3(-1, 0, 0), Vec3(1, 0, 0)}, 1e-9, kInfinity, out, ctx);
  REQUIRE(out.crossings.size() == 4);
  CHECK(out.crossings[0].t == doctest::Approx(1));
  CHECK(out.crossings[1].t == doctest::Approx(4));
  CHECK_FALSE(out.crossings[1].entering);
  // The cut face belongs to the subtracted slab, its normal flipped to face out of the result.
  CHECK(out.crossings[1].normal.x() > 0);
  CHECK(out.crossings[2].t == doctest::Approx(6));
  CHECK(out.crossings[2].entering);
  CHECK(diff->inside(Vec3(2, 0, 0)));
  CHECK_FALSE(diff->inside(Vec3(4, 0, 0)));
}

TEST_CASE("inverse of a union is the intersection of the inverted children") {
  std::vector<std::unique_ptr<Object>> kids;
  kids.push_back(slab(0, 2));
  kids.push_back(slab(1, 3));
  CsgNode node(CsgOp::Union, std::move(kids));
  node.invert();
  CHECK(node.op() == CsgOp::Intersection);
  CHECK(node.inside(Vec3(-1, 0, 0)));
  CHECK_FALSE(node.inside(Vec3(1.5, 0, 0)));
  CHECK(node.inside(Vec3(4, 0, 0)));
}

namespace {

// The same tree as plain intervals on x, evaluated by hand: the oracle for the random trees.
struct SlabSpec {
  double lo, hi;
  bool inverted;
  bool contains(double x) const { return (x > lo && x < hi) != inverted; }
};
struct TreeSpec {
  std::vector<SlabSpec> kids;
  CsgOp op = CsgOp::Union;
  bool difference = false;               // kids[0] minus the rest
  std::optional<SlabSpec> outer_cut;     // the whole tree minus this slab
  bool contains(double x) const {
    bool in;
    if (difference) {
      in = kids[0].contains(x);
      for (size_t i = 1; i < kids.size(); ++i) in = in && !kids[i].contains(x);
    } else if (op == CsgOp::Intersection) {
      in = true;
      for (const auto& k : kids) in = in && k.contains(x);
    } else {  // union and merge enclose the same solid
      in = false;
      for (const auto& k : kids) in = in || k.contains(x);
    }
    return in && !(outer_cut && outer_cut->contains(x));
  }
};

}  // namespace

TEST_CASE("random slab CSG trees: inside() and the spans agree with the tree evaluated by hand") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5, 5);
  RenderContext ctx;
  for (int trial = 0; trial < 300; ++trial) {
    TreeSpec spec;
    std::vector<std::unique_ptr<Object>> kids;
    const int n = 2 + trial % 3;
    for (int i = 0; i < n; ++i) {
      double a = u(rng), b = u(rng);
      if (a > b) std::swap(a, b);
      kids.push_back(slab(a, b + 0.1));
      const bool inverted = trial % 5 == 0 && i == 1;
      if (inverted) kids.back()->invert();
      spec.kids.push_back({a, b + 0.1, inverted});
    }
    spec.op = static_cast<CsgOp>(trial % 3);
    spec.difference = trial % 7 == 0;
    std::unique_ptr<Object> node = spec.difference ? make_difference(std::move(kids))
                                                   : std::make_unique<CsgNode>(spec.op, std::move(kids));
    if (trial % 4 == 0) {  // nest: (node) minus a slab, so a union's internal crossings feed a sweep
      const double lo = u(rng), hi = u(rng) + 6;
      std::vector<std::unique_ptr<Object>> outer;
      outer.push_back(std::move(node));
      outer.push_back(slab(lo, hi));
      node = make_difference(std::move(outer));
      spec.outer_cut = SlabSpec{lo, hi, false};
    }
    const Ray ray{Vec3(u(rng), 0.3, 0), Vec3(trial % 2 ? 1.0 : -1.0, 0, 0)};
    CrossingList out;
    node->intersect(ray, 0, kInfinity, out, ctx);
    CHECK(out.inside_at_start == spec.contains(ray.origin.x()));
    // Between the crossings the state, and the inside test, must be the tree's.
    for (int k = 0; k < 50; ++k) {
      const double t = std::abs(u(rng)) * 2.5;
      int before = -1;
      for (size_t c = 0; c < out.crossings.size(); ++c)
        if (out.crossings[c].t < t) before = int(c);
      bool near = false;
      for (const auto& c : out.crossings) near |= std::abs(c.t - t) < 1e-9;
      if (near) continue;
      const bool expected = spec.contains(ray.at(t).x());
      CHECK(out.inside_after(before) == expected);
      CHECK(node->inside(ray.at(t)) == expected);
    }
  }
}

namespace {

// 40 overlapping spheres (child 39 repeats child 3: crossings at equal t), for the nodes with
// a hierarchy over their children; the oracle combines every child's list, met or not.
std::vector<std::unique_ptr<Object>> many_spheres() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3, 3), r(0.2, 0.9);
  std::vector<std::unique_ptr<Object>> kids;
  Vec3 c3 = Vec3::Zero();
  for (int i = 0; i < 39; ++i) {
    const Vec3 c(u(rng), u(rng), u(rng));
    if (i == 3) c3 = c;
    kids.push_back(std::make_unique<Primitive>(make_sphere(c, i == 3 ? 0.7 : r(rng))));
  }
  kids.push_back(std::make_unique<Primitive>(make_sphere(c3, 0.7)));
  return kids;
}

CrossingList all_children(const CsgNode& node, const Ray& ray, double tmax, RenderContext& ctx) {
  std::vector<CrossingList> lists(node.children().size());
  for (size_t i = 0; i < lists.size(); ++i) node.children()[i]->intersect(ray, 1e-4, tmax, lists[i], ctx);
  return run(node.op(), lists);
}

}  // namespace

TEST_CASE("many children: the hierarchy, nearest, occludes and the intersection's early end change no answer") {
  std::vector<std::unique_ptr<CsgNode>> nodes;
  for (CsgOp op : {CsgOp::Union, CsgOp::Merge, CsgOp::Intersection})
    nodes.push_back(std::make_unique<CsgNode>(op, many_spheres()));
  std::vector<std::unique_ptr<Object>> pair;
  pair.push_back(std::make_unique<Primitive>(make_sphere(Vec3::Zero(), 1)));
  pair.push_back(std::make_unique<Primitive>(make_sphere(Vec3(0.5, 0, 0), 1)));
  nodes.push_back(std::make_unique<CsgNode>(CsgOp::Intersection, std::move(pair)));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-4, 4);
  RenderContext ctx;
  int crossings = 0, ties = 0;
  for (const auto& node : nodes)
    for (int k = 0; k < 300; ++k) {
      const Ray ray{Vec3(u(rng), u(rng), -6), Vec3(0.1 * u(rng), 0.1 * u(rng), 1).normalized()};
      const double tmax = k % 3 ? kInfinity : 7.0;
      const CrossingList want = all_children(*node, ray, tmax, ctx);
      CrossingList got;
      node->intersect(ray, 1e-4, tmax, got, ctx);
      REQUIRE(got.crossings.size() == want.crossings.size());
      CHECK(got.inside_at_start == want.inside_at_start);
      for (size_t i = 0; i < got.crossings.size(); ++i) {
        CHECK(got.crossings[i].t == want.crossings[i].t);
        CHECK(got.crossings[i].prim == want.crossings[i].prim);
        CHECK(got.crossings[i].inside_after == want.crossings[i].inside_after);
      }
      crossings += int(want.crossings.size());
      Crossing first;
      const bool found = node->nearest(ray, 1e-4, tmax, RaySight::All, first, ctx);
      REQUIRE(found == !want.crossings.empty());
      if (found) {
        CHECK(first.t == want.crossings[0].t);
        CHECK(first.prim == want.crossings[0].prim);  // at equal t the lower child, as in the list
        ties += want.crossings.size() > 1 && want.crossings[1].t == want.crossings[0].t;
      }
      CHECK(node->occludes(ray, 1e-4, tmax, ctx) == !want.crossings.empty());
    }
  CHECK(crossings > 500);
  CHECK(ties > 3);
}
