// warp { turbulence | repeat | black_hole | cylindrical | spherical | toroidal | planar ... }:
// the first of those words says the kind; the others must be ones that kind takes.
#include <algorithm>

#include "parser/evaluator.h"
#include "parser/texture/pattern_build.h"

namespace pss {

namespace {

struct WarpKindWord {
  const char* word;
  Warp::Kind kind;
};
const WarpKindWord kWarpKinds[] = {{"repeat", Warp::Kind::Repeat},          {"black_hole", Warp::Kind::BlackHole},
                                   {"cylindrical", Warp::Kind::Cylindrical}, {"spherical", Warp::Kind::Spherical},
                                   {"toroidal", Warp::Kind::Toroidal},       {"planar", Warp::Kind::Planar},
                                   {"turbulence", Warp::Kind::Turbulence}};

const char* kind_word(Warp::Kind k) {
  for (const auto& w : kWarpKinds)
    if (w.kind == k) return w.word;
  return "turbulence";
}

// The kinds each keyword other than the kind words may be used with.
bool allowed(const std::string& w, Warp::Kind k) {
  using K = Warp::Kind;
  if (w == "octaves" || w == "omega" || w == "lambda") return k == K::Turbulence || k == K::BlackHole;
  if (w == "offset" || w == "flip") return k == K::Repeat;
  if (w == "strength" || w == "falloff" || w == "inverse") return k == K::BlackHole;
  if (w == "orientation" || w == "dist_exp") return k == K::Cylindrical || k == K::Spherical || k == K::Toroidal;
  if (w == "major_radius") return k == K::Toroidal;
  return false;
}

}  // namespace

Warp PatternBuild::eval_warp(const Block& b) {
  Warp warp;
  bool kind_set = false;
  auto num = [&](const Item& it) {
    return Evaluator::require_finite(ev_.eval_float(*it.args[0]), it.args[0]->loc, "'" + it.word + "'");
  };
  auto vec = [&](const Expr& e, const std::string& what) {
    return Evaluator::require_finite(ev_.eval_vec3(e), e.loc, "'" + what + "'");
  };
  ev_.walk(b.items, [&](const Item& it) {
    const std::string& w = it.word;
    if (it.kind != ItemKind::Keyword) ev_.not_allowed(it, "warp");
    // In a black hole, repeat and turbulence place and jitter the copies of the hole.
    if (kind_set && warp.kind == Warp::Kind::BlackHole && (w == "repeat" || w == "turbulence")) {
      (w == "repeat" ? warp.repeat : warp.jitter) = vec(*it.args[0], w);
      return;
    }
    for (const auto& k : kWarpKinds)
      if (w == k.word) {
        if (kind_set && warp.kind != k.kind)
          throw_error(it.loc, std::string("'") + w + "' in a '" + kind_word(warp.kind) +
                                  "' warp (one kind per warp { })");
        warp.kind = k.kind;
        kind_set = true;
      }
    if (w == "turbulence") {
      warp.turbulence.amount = vec(*it.args[0], w);
    } else if (w == "repeat") {
      warp.direction = vec(*it.args[0], w);
    } else if (w == "black_hole") {
      warp.center = vec(*it.args[0], w);
      warp.radius = Evaluator::require_finite(ev_.eval_float(*it.args[1]), it.args[1]->loc, "black_hole radius");
    } else if (w == "planar") {
      if (!it.args.empty()) warp.orientation = vec(*it.args[0], w);
      if (it.args.size() > 1)
        warp.plane_distance = Evaluator::require_finite(ev_.eval_float(*it.args[1]), it.args[1]->loc, "planar distance");
    } else if (w == "cylindrical" || w == "spherical" || w == "toroidal") {
      // the kind alone
    } else if (!kind_set || !allowed(w, warp.kind)) {
      throw_error(it.loc, "'" + w + "' is not allowed in " +
                              (kind_set ? std::string("a '") + kind_word(warp.kind) + "' warp" : "a warp before its kind"));
    } else if (w == "octaves") {
      warp.turbulence.octaves = static_cast<int>(std::clamp(num(it), 1.0, 10.0));
    } else if (w == "omega") {
      warp.turbulence.omega = num(it);
    } else if (w == "lambda") {
      warp.turbulence.lambda = num(it);
    } else if (w == "offset") {
      warp.offset = vec(*it.args[0], w);
    } else if (w == "flip") {
      warp.flip = vec(*it.args[0], w);
    } else if (w == "strength") {
      warp.strength = num(it);
    } else if (w == "falloff") {
      warp.falloff = num(it);
    } else if (w == "inverse") {
      warp.inverse = true;
    } else if (w == "orientation") {
      warp.orientation = vec(*it.args[0], w);
    } else if (w == "dist_exp") {
      warp.dist_exp = num(it);
    } else if (w == "major_radius") {
      warp.major_radius = num(it);
    }
  });
  if (!kind_set)
    throw_error(b.loc, "warp { } needs one of turbulence, repeat, black_hole, cylindrical, spherical, toroidal, planar");
  return warp;
}

}  // namespace pss
