// PssIntersector::first_hit: the first crossing of intersect()'s list, found by walking the
// balls front to back and stopping as soon as the rest of the walk cannot change it.
//
// intersect() (trace()) collects the crossings of every crossed ball in entry order
// (ball_crossings), repairs the entry/exit alternation of rays from outside the box
// (repair_alternation) and keeps the crossings that change the state (keep_alternating). Here
// the same steps run on the crossings as they become final: a ball's crossings lie inside its
// segment, so once the walk reaches the ball whose segment starts at T, every crossing before
// T is known exactly as in the full list (the balls before it were walked in the same order,
// each seeing the same crossings already found). The first crossing the sweeps keep is then
// the full list's first crossing, and the walk stops there, with two differences, both where
// intersect() drops a crossing so that a CSG list alternates and a mesh would show it:
// - a lone last entry (a ray from outside that leaves the box within range with no exit found
//   after it) is kept. So a first hit behind an entry solves no exit: camera rays do not pay
//   for the far side of the solid.
// - a first exit of a ray from outside the box, whose entry the repair does not find, is kept:
//   the ray came in through a hole of the scan (the bunny's open base), where the implicit
//   surface closes the hole beyond every ball, and meets the wall from inside, as it would
//   through a hole of a mesh (the implicit function changes sign there: tests/test_pss_first_hit.cpp).
#include <algorithm>

#include "core/pss/intersector.h"
#include "core/pss/intersector_scratch.h"

namespace pss {

struct PssIntersector::FirstHitSweep {
  const PssIntersector& pss;
  const Ray& ray;
  Scratch& s;
  TraceStats& stats;
  double tmin, tmax;
  bool repair;       // repair_alternation's rays: from outside the box, closed surface
  double prev_t;     // repair_alternation's last crossing (tb0 at first) ...
  bool repair_inside = false;  // ... and its state
  bool keep_inside = false;    // keep_alternating's state
  bool started = false;
  bool have = false;        // `first` holds the first crossing kept in range
  bool past_range = false;  // the first change of state lies at or past tmax: none is kept
  LocalCrossing first{};

  bool decided() const { return have || past_range; }

  // The next final crossing from the balls, in order: repair_alternation's step.
  void feed(const LocalCrossing& e) {
    if (!repair) return keep(e);
    for (;;) {
      if (e.entering != repair_inside) break;
      // e repeats the state: the crossing between prev_t and it was missed.
      LocalCrossing missing;
      if (!pss.find_missing(ray, prev_t, e.t, !repair_inside, missing, s, stats)) break;
      keep(missing);
      repair_inside = missing.entering;
      prev_t = missing.t;
    }
    // A first exit whose entry the repair did not find: kept only when the implicit function
    // says the ray was inside where it met the balls (it came in through a hole); else
    // dropped, as trace() drops it (keep() then sees it repeat the state outside).
    if (!started && !e.entering && !pss.inside_at_first_ball(ray, s, stats)) started = true;
    repair_inside = e.entering;
    prev_t = e.t;
    keep(e);
  }

  // keep_alternating's step.
  void keep(const LocalCrossing& e) {
    if (decided()) return;
    // An exit first: started inside (trace() says so of a start in the box or an open scan;
    // from outside, feed() lets it through only when it was entered beyond the balls).
    if (!started) keep_inside = !e.entering;
    started = true;
    if (e.entering == keep_inside) return;  // repeats the state: dropped
    keep_inside = e.entering;
    if (e.t >= tmax) {
      past_range = true;
    } else if (e.t > tmin) {
      have = true;
      first = e;
    }
  }
};

bool PssIntersector::first_hit(const Ray& ray, double tmin, double tmax, LocalCrossing& hit,
                               ThreadContext& ctx) const {
  Scratch& s = ctx.scratch.get<Scratch>();
  TraceStats& stats = ctx.stats;
  double tb0, tb1;
  if (!prepare(ray, tmin, tmax, tb0, tb1, s, stats)) return false;
  const bool start_in_box = tb0 <= tmin, open = params_.open_surface;
  const StartSurface start = start_surface(ray, s, stats);
  // (The repair's search for the last exit of a ray that ends inside, after the balls, is
  // not needed: that state follows a kept entry, which is the answer.)
  FirstHitSweep sweep{*this, ray, s, stats, tmin, tmax, !start_in_box && !open, tb0};
  std::vector<LocalCrossing>& found = s.found;
  found.clear();
  size_t fed = 0;
  double first_t = kInfinity;
  for (size_t k = 0;; ++k) {
    // ball_crossings() stops at the same ball: past the range and past the first crossing.
    const bool last = k == s.segs.size() || (s.segs[k].t0 > tmax && s.segs[k].t0 > first_t);
    const double final_to = last ? kInfinity : s.segs[k].t0;  // every crossing before it is known
    std::sort(found.begin() + static_cast<std::ptrdiff_t>(fed), found.end(), by_t);
    while (fed < found.size() && found[fed].t < final_to && !sweep.decided()) sweep.feed(found[fed++]);
    if (sweep.decided() || last) break;
    const size_t before = found.size();
    crossings_in_ball(ray, s.segs[k], start, s, stats);
    for (size_t i = before; i < found.size(); ++i) first_t = std::min(first_t, found[i].t);
  }
  if (!sweep.have) return false;
  hit = sweep.first;
  return true;
}

}  // namespace pss
