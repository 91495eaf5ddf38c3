// PssIntersector::first_hit: the first crossing of intersect()'s list, found by walking the
// balls front to back and stopping as soon as the rest of the walk cannot change it.
//
// intersect() (trace()) collects the crossings of every crossed ball in entry order
// (ball_crossings), repairs the entry/exit alternation of rays from outside the box
// (repair_alternation), keeps the crossings that change the state (keep_alternating) and drops
// a lone last entry of a ray that leaves the box inside. Here the same steps run on the
// crossings as they become final: a ball's crossings lie inside its segment, so once the walk
// reaches the ball whose segment starts at T, every crossing before T is known exactly as in
// the full list (the balls before it were walked in the same order, each seeing the same
// crossings already found). The first crossing the sweeps keep is then the full list's first
// crossing, with one condition left: an entering one is dropped when nothing after it leaves
// the solid again, so when the ray leaves the box within range the walk goes on until any
// exit after it appears (the full sweeps keep that exit, or one the repair inserts before it).
#include <algorithm>

#include "core/pss/intersector.h"
#include "core/pss/intersector_scratch.h"

namespace pss {

struct PssIntersector::FirstHitSweep {
  const PssIntersector& pss;
  const Ray& ray;
  Scratch& s;
  TraceStats& stats;
  double tmin, tmax, tb1;
  bool repair;       // repair_alternation's rays: from outside the box, closed surface
  bool start_known;  // keep_alternating's start state is the first crossing's (start in the box, or open)
  bool need_exit;    // an entering first crossing stands only with an exit after it
  double prev_t;     // repair_alternation's last crossing (tb0 at first) ...
  bool repair_inside = false;  // ... and its state
  bool keep_inside = false;    // keep_alternating's state
  bool started = false;
  bool have = false;        // `first` holds the first crossing kept in range
  bool past_range = false;  // the first change of state lies at or past tmax: none is kept
  bool confirmed = false;   // an exit follows `first`
  LocalCrossing first{};

  bool decided() const { return past_range || (have && (!first.entering || !need_exit || confirmed)); }
  bool kept() const { return have && (!first.entering || !need_exit || confirmed); }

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
    repair_inside = e.entering;
    prev_t = e.t;
    keep(e);
  }

  // keep_alternating's step.
  void keep(const LocalCrossing& e) {
    if (!started) keep_inside = start_known && !e.entering;  // trace(): an exit first, started inside
    started = true;
    if (e.entering == keep_inside) return;  // repeats the state: dropped
    keep_inside = e.entering;
    if (have) {
      confirmed = confirmed || !e.entering;
    } else if (e.t >= tmax) {
      past_range = true;
    } else if (e.t > tmin) {
      have = true;
      first = e;
    }
  }

  // Any exit found after `first`, final or not, is kept by the full sweeps, or an exit the
  // repair inserts before it is.
  void look_for_exit(const std::vector<LocalCrossing>& found) {
    for (const LocalCrossing& f : found) confirmed = confirmed || (!f.entering && f.t > first.t);
  }

  // The balls are done: repair_alternation's search for the last exit of a ray that ends inside.
  void finish() {
    LocalCrossing missing;
    if (repair && repair_inside && pss.find_missing(ray, prev_t, tb1, false, missing, s, stats)) keep(missing);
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
  FirstHitSweep sweep{*this, ray, s, stats, tmin, tmax, tb1, !start_in_box && !open, start_in_box || open,
                      !open && tb1 < tmax, tb0};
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
    if (sweep.have) sweep.look_for_exit(found);
    if (sweep.decided() || last) break;
    const size_t before = found.size();
    crossings_in_ball(ray, s.segs[k], start, s, stats);
    for (size_t i = before; i < found.size(); ++i) first_t = std::min(first_t, found[i].t);
  }
  if (!sweep.decided() && sweep.have) sweep.finish();
  if (!sweep.kept()) return false;
  hit = sweep.first;
  return true;
}

}  // namespace pss
