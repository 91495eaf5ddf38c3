// Built-ins that ask an object about its geometry: min_extent, max_extent, inside and trace.
// The object is built once (the builder's render objects, shape factories included) and kept
// for further questions, so trace() in a loop (tracevines.pov) costs one ray each.
#include <cmath>

#include "core/scene_bvh.h"
#include "parser/builder.h"
#include "parser/evaluator.h"

namespace pss {

struct QueriedObject {
  std::shared_ptr<const ObjectDesc> keep;  // the description its key points to stays alive
  Scene built;
  std::unique_ptr<SceneBvh> bvh;
};

namespace {

// POV-Ray's bound of an unbounded object (measured: min_extent(plane) = -1e10 each way).
constexpr double kBoundHuge = 1e10;

Value vec3_of(const Vec3& v) { return Value::vec({v.x(), v.y(), v.z()}); }

}  // namespace

const QueriedObject& Evaluator::queried_object(const Expr& arg, const std::string& fn) {
  const Value v = eval(arg);
  if (v.kind != ValueKind::Object)
    throw_error(arg.loc, "'" + fn + "' needs an object identifier, found " + kind_name(v.kind));
  auto found = queried_.find(v.object.get());
  if (found != queried_.end()) return *found->second;
  auto q = std::make_shared<QueriedObject>();
  q->keep = v.object;
  SceneDesc one;
  one.objects.push_back(v.object);
  q->built = build_scene(std::move(one), [this](const std::string& name, const std::string& folder,
                                                  const std::string& what) { return find_file(name, folder, what); });
  q->bvh = std::make_unique<SceneBvh>(q->built.objects);
  return *queried_.emplace(v.object.get(), std::move(q)).first->second;
}

std::optional<Value> Evaluator::object_query_call(const Expr& e) {
  const std::string& n = e.text;
  auto count = [&](size_t lo, size_t hi) {
    if (e.args.size() < lo || e.args.size() > hi)
      throw_error(e.loc, "'" + n + "' takes " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + " or " + std::to_string(hi)) +
                             " arguments, found " + std::to_string(e.args.size()));
  };
  if (n == "min_extent" || n == "max_extent") {
    count(1, 1);
    const QueriedObject& q = queried_object(*e.args[0], n);
    AABB box;
    for (const auto& o : q.built.objects) {
      const AABB b = o->bounds();
      box.extend(b.lo);
      box.extend(b.hi);
    }
    if (box.empty()) return vec3_of(Vec3::Zero());
    const Vec3 corner = (n == "min_extent" ? box.lo : box.hi).cwiseMax(Vec3::Constant(-kBoundHuge)).cwiseMin(Vec3::Constant(kBoundHuge));
    return vec3_of(corner);
  }
  if (n == "inside") {
    count(2, 2);
    const QueriedObject& q = queried_object(*e.args[0], n);
    const Vec3 p = eval_vec3(*e.args[1]);
    for (const auto& o : q.built.objects)
      if (o->inside(p)) return Value::number(1);
    return Value::number(0);
  }
  if (n == "trace") return trace_call(e);
  return std::nullopt;
}

// trace(Object, Start, Direction [, Normal]): the first point where the ray meets the object,
// <0,0,0> when it misses; Normal (a declared identifier) gets the outward unit normal there,
// or <0,0,0> (POV-Ray, measured).
Value Evaluator::trace_call(const Expr& e) {
  if (e.args.size() < 3 || e.args.size() > 4)
    throw_error(e.loc, "'trace' takes 3 or 4 arguments, found " + std::to_string(e.args.size()));
  const QueriedObject& q = queried_object(*e.args[0], "trace");
  const Vec3 start = require_finite(eval_vec3(*e.args[1]), e.args[1]->loc, "trace() start");
  const Vec3 dir = require_finite(eval_vec3(*e.args[2]), e.args[2]->loc, "trace() direction");
  Slot* normal_slot = nullptr;
  if (e.args.size() == 4) {
    const Expr& a = *e.args[3];
    if (a.kind != ExprKind::Ident) throw_error(a.loc, "trace()'s fourth argument must be an identifier");
    normal_slot = find_slot(a.text);
    if (!normal_slot) throw_error(a.loc, "'" + a.text + "' is not declared (trace() sets it; declare it first)");
  }
  Vec3 point = Vec3::Zero(), normal = Vec3::Zero();
  if (dir.norm() > 0) {
    RenderContext ctx;
    const Ray ray{start, dir.normalized()};
    const Hit hit = q.bvh->closest(ray, 1e-6, kInfinity, ctx);
    if (hit.found()) {
      point = ray.at(hit.t);
      if (hit.crossing.normal.norm() > 0) normal = hit.crossing.normal.normalized();
    }
  }
  if (normal_slot) store(*normal_slot, vec3_of(normal), e.loc);
  return vec3_of(point);
}

}  // namespace pss
