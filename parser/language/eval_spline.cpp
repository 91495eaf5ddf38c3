// spline { [Name] [type] t1, <v1> [,] t2, <v2> ... } and spline calls S(t) | S(t, type)
// (r3_3 "Spline"). The body's items run as any body's do, so directives and macros may give
// the points (meshmaker.inc's BuildSpline writes them in a #while loop).
#include <cmath>

#include "core/function/spline.h"
#include "parser/evaluator.h"

namespace pss {

namespace {

Spline::Type spline_type(const std::string& word) {
  if (word == "quadratic_spline") return Spline::Type::Quadratic;
  if (word == "cubic_spline") return Spline::Type::Cubic;
  if (word == "natural_spline") return Spline::Type::Natural;
  return Spline::Type::Linear;
}

}  // namespace

std::shared_ptr<const Spline> Evaluator::eval_spline(const Block& b) {
  auto s = std::make_shared<Spline>();
  bool have_t = false;  // a parameter waits for its point
  double t = 0;
  FileLoc t_loc;
  walk(b.items, [&](const Item& it) {
    if (it.kind == ItemKind::Keyword) return s->set_type(spline_type(it.word));
    if (it.kind != ItemKind::Expr) not_allowed(it, "spline");
    const Expr& e = *it.args[0];
    const Value v = eval(e);
    if (v.kind == ValueKind::Spline) {  // spline { Name ... }: a copy to start from
      if (s->size() > 0 || have_t) throw_error(e.loc, "a spline identifier must come first in 'spline { }'");
      *s = *v.spline;
      return;
    }
    if (!have_t) {
      if (v.kind != ValueKind::Float)
        throw_error(e.loc, std::string("expected a spline point's parameter (a float), found ") + kind_name(v.kind));
      t = require_finite(v.v[0], e.loc, "a spline point's parameter");
      t_loc = e.loc;
      have_t = true;
      return;
    }
    if (v.kind != ValueKind::Float && v.kind != ValueKind::Vector && v.kind != ValueKind::Color)
      throw_error(e.loc, std::string("expected the spline's point (a vector) after its parameter, found ") +
                             kind_name(v.kind));
    double c[Spline::kMaxComponents];
    const bool single = v.kind == ValueKind::Float;  // a float stands for a vector of it
    const size_t n = single ? Spline::kMaxComponents : std::min<size_t>(v.v.size(), Spline::kMaxComponents);
    for (size_t k = 0; k < n; ++k) c[k] = require_finite(v.v[single ? 0 : k], e.loc, "a spline point");
    s->insert(t, c, single ? 1 : static_cast<int>(n));
    have_t = false;
  });
  if (have_t) throw_error(t_loc, "this spline parameter has no point after it");
  s->prepare();
  return s;
}

// S(t) gives a vector of the spline's components; S(t, type) interpolates it as that type.
Value Evaluator::spline_call(const Expr& e, const Spline& s) {
  if (e.args.empty() || e.args.size() > 2)
    throw_error(e.loc, "spline '" + e.text + "' takes its parameter and an optional spline type, found " +
                           std::to_string(e.args.size()) + " arguments");
  const double t = eval_float(*e.args[0]);
  Spline::Type type = s.type();
  if (e.args.size() == 2) {
    const Expr& w = *e.args[1];
    if (w.kind != ExprKind::Ident || !is_spline_type(w.text))
      throw_error(w.loc, "a spline call's second argument is a spline type (linear_spline, quadratic_spline, "
                         "cubic_spline or natural_spline)");
    type = spline_type(w.text);
  }
  if (s.size() == 0) throw_error(e.loc, "spline '" + e.text + "' has no points");
  const Spline::Vector r = s.eval(t, type);
  return Value::vec(std::vector<double>(r.begin(), r.begin() + s.components()));
}

}  // namespace pss
