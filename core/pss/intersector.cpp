#include "core/pss/intersector.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>

namespace pss {

namespace {

// Per-thread scratch: no allocation per ray once warm.
struct Scratch {
  std::vector<uint32_t> ids;
  std::vector<LocalCrossing> found;
  Neighbourhood nb;
  uint32_t nb_ball = UINT32_MAX;  // the ball whose neighbours nb holds
  uint64_t nb_owner = 0;           // ... of which intersector (serial, never reused)
  // The crossings this thread's latest rays returned (object space), and of which
  // intersector: the integrator starts its shadow, reflected and refracted rays at them.
  static constexpr size_t kRecent = 16;
  std::array<Vec3, kRecent> recent_at, recent_normal;
  size_t recent_count = 0, recent_next = 0;
  uint64_t recent_owner = 0;
};
thread_local Scratch tls;
// Intersector serials: an address could be reused by a later point set, a serial is not.
std::atomic<uint64_t> next_serial{1};

// The ray's entry/exit parameters of the box, or false when it misses it in (tmin, tmax).
bool clip_box(const AABB& box, const Ray& ray, double tmin, double tmax, double& t0, double& t1) {
  t0 = tmin;
  t1 = tmax;
  for (int a = 0; a < 3; ++a) {
    const double d = ray.dir[a];
    if (d == 0) {
      if (ray.origin[a] < box.lo[a] || ray.origin[a] > box.hi[a]) return false;
      continue;
    }
    double ta = (box.lo[a] - ray.origin[a]) / d, tb = (box.hi[a] - ray.origin[a]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

PssIntersector::PssIntersector(const std::vector<Vec3>& centres, const Projector& projector,
                               const BallHierarchy& balls, BallCache& cache)
    : centres_(centres),
      projector_(projector),
      balls_(balls),
      cache_(cache),
      params_(projector.params()),
      serial_(next_serial.fetch_add(1)) {
  for (const Vec3& c : centres) bounds_.extend(c);
  if (!bounds_.empty()) {
    const Vec3 grow = Vec3::Constant(params_.ball() * (1 + 1e-6) + 1e-9 * (bounds_.hi - bounds_.lo).maxCoeff());
    bounds_.lo -= grow;
    bounds_.hi += grow;
  }
}

void PssIntersector::segments(const Ray& ray, double t0, double t1, std::vector<Segment>& out) const {
  out.clear();
  balls_.collect(ray, t0, t1, tls.ids);
  const double br = params_.ball();
  const double dd = ray.dir.squaredNorm();
  for (uint32_t id : tls.ids) {
    // |o + t d - c|^2 = Br^2 around the point of the line nearest c (stable in double).
    const Vec3 oc = ray.origin - centres_[id];
    const double tc = -oc.dot(ray.dir) / dd;
    const double dist2 = (oc + tc * ray.dir).squaredNorm();
    if (dist2 >= br * br) continue;
    const double half = std::sqrt((br * br - dist2) / dd);
    const double a = std::max(tc - half, t0), b = std::min(tc + half, t1);
    if (a >= b) continue;
    out.push_back({id, a, b, std::sqrt(dist2)});
  }
}

void PssIntersector::ball_neighbours(uint32_t ball) const {
  // One neighbour search per ball covers every projection inside it. The list must be a pure
  // function of the ball (same anchor, same radius, hence the same points in the same order):
  // then every fit is bitwise the same whichever thread or ray computes it. A fit that had to
  // re-gather elsewhere moved the anchor, so the check includes it.
  Scratch& s = tls;
  const double radius = params_.support() + params_.ball() * 1.25;
  if (s.nb_ball == ball && s.nb_owner == serial_ && s.nb.anchor == centres_[ball] && s.nb.radius == radius) return;
  projector_.gather(centres_[ball], radius, s.nb);
  s.nb_ball = ball;
  s.nb_owner = serial_;
}

LocalSurface PssIntersector::centre_fit(uint32_t ball, TraceStats& stats) const {
  bool hit = false;
  LocalSurface fit = cache_.get(
      ball, centres_[ball], 1.0 / params_.h,
      [&] {
        ball_neighbours(ball);
        return projector_.fit(centres_[ball], tls.nb);
      },
      hit);
  ++(hit ? stats.pss_cache_hits : stats.pss_cache_misses);
  return fit;
}

bool PssIntersector::solve(const Ray& ray, const Segment& seg, double t_start, LocalCrossing& hit,
                           TraceStats& stats) const {
  Scratch& s = tls;
  ball_neighbours(seg.ball);
  const double eps = params_.eps();
  double t = t_start;
  // The latest iterates on either side of the surface (f = offset > 0 outside, < 0 inside):
  // once both exist they bracket a root of the continuous f(t), and every later iterate is
  // kept inside the bracket, so the iteration cannot cycle.
  double t_out = 0, f_out = 0, t_in = 0, f_in = 0;
  bool have_out = false, have_in = false;
  int kept_out = 0, kept_in = 0;  // iterations an end of the bracket survived (Illinois)
  double tp = 0, Fp = 0;          // the previous iterate and its step
  bool have_prev = false;
  int proj = 0;
  bool converged = false;
  LocalSurface last;
  // A bracketed root may use more projections than a free iteration: it is a real crossing.
  int limit = params_.max_iterations;
  while (proj < limit) {
    const Vec3 x = ray.at(t);
    const LocalSurface fit = projector_.fit(x, s.nb);
    ++proj;
    ++stats.pss_projections;
    if (!fit.valid()) break;
    const double f = fit.offset;
    if (std::abs(f) < eps) {
      converged = true;
      last = fit;
      break;
    }
    if (f > 0) {
      t_out = t, f_out = f, have_out = true, kept_out = 0, ++kept_in;
    } else {
      t_in = t, f_in = f, have_in = true, kept_in = 0, ++kept_out;
    }
    const bool bracketed = have_out && have_in;
    if (bracketed) limit = 2 * params_.max_iterations;
    // Cut the ray with this fit, parametrised around the current point for precision, and
    // keep the root nearest the current point inside the ball.
    double a, b, c, roots[2];
    fit.ray_quadratic(x, ray.dir, a, b, c);
    const int n = quadratic_roots_in(a, b, c, seg.t0 - t, seg.t1 - t, roots);
    double tn = kInfinity;
    if (n > 0) {
      tn = t + (n == 2 && std::abs(roots[1]) < std::abs(roots[0]) ? roots[1] : roots[0]);
      // The map t -> (root of the fit at ray(t)) converges linearly; a secant step on
      // F(t) = root(t) - t through the last two iterates (Aitken's delta-squared on the first
      // three, Steffensen-like afterwards) makes it superlinear and turns 2-cycles into their
      // midpoint.
      const double F = tn - t;
      if (have_prev && F != Fp) {
        const double ts = t - F * (t - tp) / (F - Fp);
        if (std::isfinite(ts) && ts >= seg.t0 && ts <= seg.t1) tn = ts;
      }
      have_prev = true;
      tp = t;
      Fp = F;
    } else if (!bracketed) {
      break;  // the iterate leaves the ball: it holds no crossing of its own
    }
    if (bracketed) {
      const double lo = std::min(t_out, t_in), hi = std::max(t_out, t_in);
      if (!(tn > lo && tn < hi)) {
        // Regula falsi on the bracket, with Illinois' halving of an end that stays put, so
        // the bracket shrinks superlinearly from both sides.
        const double fo = kept_out >= 2 ? 0.5 * f_out : f_out;
        const double fi = kept_in >= 2 ? 0.5 * f_in : f_in;
        tn = t_out - fo * (t_in - t_out) / (fi - fo);
        if (!(tn > lo && tn < hi)) tn = 0.5 * (lo + hi);
        have_prev = false;  // the secant history no longer describes the iterates
      }
    }
    t = tn;
  }
  if (!converged) {
    // Only a ball that used up its iterations is stalled; one whose iterate left it (or left
    // the support) holds no crossing of its own. Neither gives a hit: a hit is a point
    // within epsilon of its own projection.
    if (proj >= limit) ++stats.pss_non_converged;
    return false;
  }
  hit.t = t;
  hit.normal = last.normal;
  hit.entering = last.normal.dot(ray.dir) < 0;
  hit.surface_id = 0;
  ++stats.pss_hits;
  ++stats.pss_projections_per_hit[static_cast<size_t>(std::min(proj, TraceStats::kProjHistogram - 1))];
  return true;
}

void PssIntersector::refine_start(const Ray& ray, const std::vector<Segment>& segs, const Segment& seg,
                                  double& r, TraceStats& stats) const {
  const Vec3 x0 = ray.at(r);
  uint32_t best = seg.ball;
  double best_d2 = (centres_[seg.ball] - x0).squaredNorm();
  for (const Segment& o : segs) {
    const double d2 = (centres_[o.ball] - x0).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = o.ball;
    }
  }
  if (best == seg.ball) return;
  const LocalSurface near = centre_fit(best, stats);
  if (!near.valid()) return;
  double a, b, c, roots[2];
  near.ray_quadratic(x0, ray.dir, a, b, c);
  const int n = quadratic_roots_in(a, b, c, seg.t0 - r, seg.t1 - r, roots);
  if (n == 0) return;
  r += (n == 2 && std::abs(roots[1]) < std::abs(roots[0])) ? roots[1] : roots[0];
}

bool PssIntersector::find_missing(const Ray& ray, const std::vector<Segment>& segs, double lo, double hi,
                                  bool entering, LocalCrossing& hit, TraceStats& stats) const {
  // Sign of each overlapping ball's centre polynomial at the middle of its segment (inside
  // (lo, hi)), in order along the ray.
  struct Probe {
    double t;
    bool outside;
    size_t seg;
  };
  thread_local std::vector<Probe> probes;
  probes.clear();
  for (size_t i = 0; i < segs.size(); ++i) {
    const Segment& g = segs[i];
    if (g.t1 <= lo || g.t0 >= hi) continue;
    const LocalSurface f = centre_fit(g.ball, stats);
    if (!f.valid()) continue;
    const double tm = std::clamp(0.5 * (g.t0 + g.t1), lo, hi);
    double a, b, c;
    f.ray_quadratic(ray.at(tm), ray.dir, a, b, c);
    probes.push_back({tm, c > 0, i});
  }
  std::sort(probes.begin(), probes.end(), [](const Probe& a, const Probe& b) { return a.t < b.t; });
  // Not at the neighbouring crossings themselves.
  const double gap = 0.02 * params_.h / ray.dir.norm();
  for (size_t k = 0; k + 1 < probes.size(); ++k) {
    // entering: from outside (f > 0) to inside; exiting: the reverse.
    if (probes[k].outside != entering || probes[k + 1].outside == entering) continue;
    const Segment& sa = segs[probes[k].seg];
    const Segment& sb = segs[probes[k + 1].seg];
    Segment span{sa.key <= sb.key ? sa.ball : sb.ball, std::max(std::min(sa.t0, sb.t0), lo + gap),
                 std::min(std::max(sa.t1, sb.t1), hi - gap), 0};
    if (!(span.t0 < span.t1)) continue;
    const double t_start = std::clamp(0.5 * (probes[k].t + probes[k + 1].t), span.t0, span.t1);
    if (solve(ray, span, t_start, hit, stats) && hit.entering == entering && hit.t > lo && hit.t < hi)
      return true;
  }
  return false;
}

int PssIntersector::centre_roots(const Ray& ray, const Segment& seg, LocalSurface& centre, double& a,
                                 double& b, double roots[2], TraceStats& stats) const {
  centre = centre_fit(seg.ball, stats);
  if (!centre.valid()) return 0;
  double c;
  centre.ray_quadratic(ray.at(seg.t0), ray.dir, a, b, c);
  return quadratic_roots_in(a, b, c, 0, seg.t1 - seg.t0, roots);
}

PssIntersector::StartSurface PssIntersector::start_surface(const Ray& ray, const std::vector<Segment>& segs,
                                                          TraceStats& stats) const {
  StartSurface start;
  const Vec3& o = ray.origin;
  if (segs.size() < 2 || (o.array() < bounds_.lo.array()).any() || (o.array() > bounds_.hi.array()).any())
    return start;
  // A crossing this thread just returned: its point is within epsilon of its projection, so the
  // probe below would find the origin on the surface, with the same orientation unless the ray
  // grazes it (then the probe decides): the same answer without the projection.
  const Scratch& s = tls;
  if (s.recent_owner == serial_) {
    const double len = ray.dir.norm(), near = 0.5 * params_.eps();
    for (size_t i = 0; i < s.recent_count; ++i) {
      if ((s.recent_at[i] - o).squaredNorm() >= near * near) continue;
      const double cosine = s.recent_normal[i].dot(ray.dir) / len;
      if (std::abs(cosine) < 0.05) break;
      start.skip_to = 0.1 * params_.h / len;
      start.exiting = cosine > 0;
      return start;
    }
  }
  const LocalSurface at = projector_.fit(o);
  ++stats.pss_projections;
  if (at.valid() && std::abs(at.offset) < kStartSurface * params_.eps()) {
    start.skip_to = 0.1 * params_.h / ray.dir.norm();
    start.exiting = at.normal.dot(ray.dir) > 0;
  }
  return start;
}

void PssIntersector::remember(const Vec3& at, const Vec3& normal) const {
  Scratch& s = tls;
  if (s.recent_owner != serial_) {
    s.recent_owner = serial_;
    s.recent_count = s.recent_next = 0;
  }
  s.recent_at[s.recent_next] = at;
  s.recent_normal[s.recent_next] = normal;
  s.recent_next = (s.recent_next + 1) % Scratch::kRecent;
  s.recent_count = std::min(s.recent_count + 1, Scratch::kRecent);
}

bool PssIntersector::trace(const Ray& ray, double tmin, double tmax, bool first_only,
                           std::vector<LocalCrossing>* out, TraceStats& stats) const {
  double tb0, tb1;
  if (!(ray.dir.squaredNorm() > 0) || bounds_.empty() || !clip_box(bounds_, ray, tmin, kInfinity, tb0, tb1))
    return false;
  const bool start_in_box = tb0 <= tmin;
  if (!start_in_box && tb0 > tmax) return false;  // nothing in range, and the start is outside
  ++stats.pss_rays;

  thread_local std::vector<Segment> segs;
  segments(ray, tb0, tb1, segs);
  std::sort(segs.begin(), segs.end(), [](const Segment& a, const Segment& b) { return a.t0 < b.t0; });
  stats.pss_balls_crossed += segs.size();

  std::vector<LocalCrossing>& found = tls.found;
  found.clear();
  const double len = ray.dir.norm();
  const double match = 0.25 * params_.h / len;  // same crossing seen from another ball
  double first_t = kInfinity;
  const double need_to = first_only ? tmin : tmax;
  const StartSurface start = first_only ? StartSurface{} : start_surface(ray, segs, stats);
  for (const Segment& seg : segs) {
    // Past the range and past the first crossing: nothing left that can change the answer.
    if (seg.t0 > need_to && seg.t0 > first_t) break;
    LocalSurface centre;
    double a, b, roots[2];
    const int n = centre_roots(ray, seg, centre, a, b, roots, stats);
    bool tried = false;
    for (int i = 0; i < n; ++i) {
      const double r = seg.t0 + roots[i];
      const bool exiting = 2 * a * roots[i] + b > 0;
      if (start.skips(r, exiting)) continue;
      bool known = false;
      for (const LocalCrossing& f : found)
        if (f.entering != exiting && std::abs(f.t - r) < match) known = true;
      if (known) continue;
      tried = true;
      LocalCrossing hit;
      double r0 = r;
      refine_start(ray, segs, seg, r0, stats);
      if (solve(ray, seg, r0, hit, stats)) {
        found.push_back(hit);
        first_t = std::min(first_t, hit.t);
      }
    }
    if (tried) ++stats.pss_balls_tried;
  }
  std::sort(found.begin(), found.end(), [](const LocalCrossing& a, const LocalCrossing& b) { return a.t < b.t; });

  // Repair the alternation where the state is known: outside before the box, and outside
  // after it. A crossing that repeats the state means one of the other kind was missed before
  // it; a ray that would end inside missed its last exit.
  if (!first_only && !start_in_box && !params_.open_surface) {
    bool state = false;
    double prev_t = tb0;
    for (size_t i = 0; i <= found.size(); ++i) {
      const bool at_end = i == found.size();
      if (at_end && !state) break;
      if (!at_end && found[i].entering != state) {
        state = found[i].entering;
        prev_t = found[i].t;
        continue;
      }
      // found[i] repeats the state (or the ray ends inside): look for the missing one.
      const double hi = at_end ? tb1 : found[i].t;
      LocalCrossing hit;
      if (find_missing(ray, segs, prev_t, hi, !state, hit, stats)) {
        found.insert(found.begin() + static_cast<std::ptrdiff_t>(i), hit);
        state = hit.entering;
        prev_t = hit.t;
        continue;  // found[i] is now the repeated crossing again: re-examined next round
      }
      if (at_end) break;
      state = found[i].entering;  // give up on this gap; the sweep below drops the repeat
      prev_t = found[i].t;
    }
  }

  // The start state: outside when the start is outside the balls' box, else from the first
  // crossing (an exit first means the ray started inside). An open scan has no outside to
  // speak of: its "inside" is the half-space behind the sheet (like POV-Ray's disc), which
  // reaches beyond the box, so a ray from behind meets an exit first and must keep it, or
  // the sheet is invisible from its back.
  bool inside = (start_in_box || params_.open_surface) && !found.empty() && !found.front().entering;
  const bool start_state = inside;
  if (out) {
    // Keep the crossings that change the state: duplicates of one crossing from overlapping
    // balls, and isolated spurious ones, drop out, so the list alternates.
    size_t first_out = out->size();
    for (const LocalCrossing& f : found) {
      if (f.entering == inside) continue;
      inside = f.entering;
      if (f.t > tmin && f.t < tmax) {
        out->push_back(f);
        remember(ray.at(f.t), f.normal);
      }
    }
    // The ray leaves the box within range, so around a solid it must end outside: a lone
    // last entry is spurious. An open scan keeps it: that is where the ray meets the sheet.
    if (!params_.open_surface && inside && tb1 < tmax && out->size() > first_out && out->back().entering) out->pop_back();
  }
  return start_state;
}

bool PssIntersector::intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                               TraceStats& stats) const {
  return trace(ray, tmin, tmax, false, &out, stats);
}

bool PssIntersector::inside(const Vec3& p, TraceStats& stats) const {
  if ((p.array() < bounds_.lo.array()).any() || (p.array() > bounds_.hi.array()).any()) return false;
  // Three fixed directions away from the axes (axis-aligned scans hit lattice-like clouds
  // along their rows); a majority vote rides over a single ray slipping through a pinhole.
  static const Vec3 dirs[3] = {Vec3(0.5773, 0.5774, 0.5775).normalized(),
                               Vec3(-0.7071, 0.1, 0.7).normalized(), Vec3(0.2, -0.95, 0.25).normalized()};
  int votes = 0;
  for (int i = 0; i < 3; ++i) {
    if (trace({p, dirs[i]}, 0, 0, true, nullptr, stats)) ++votes;
    if (votes == 2 || votes + (2 - i) < 2) break;
  }
  return votes >= 2;
}

bool PssIntersector::occluded(const Ray& ray, double tmin, double tmax, TraceStats& stats) const {
  double tb0, tb1;
  if (!(ray.dir.squaredNorm() > 0) || bounds_.empty() || !clip_box(bounds_, ray, tmin, tmax, tb0, tb1))
    return false;
  if (!std::isfinite(tb1)) return false;
  ++stats.pss_rays;
  thread_local std::vector<Segment> segs;
  segments(ray, tb0, tb1, segs);
  stats.pss_balls_crossed += segs.size();
  // (Br - d)/Br is largest for the balls whose centre is nearest the ray: those most likely
  // to hold a surface crossing inside their segment.
  const double br = params_.ball();
  for (Segment& s : segs) s.key = (br - s.key) / br;
  std::sort(segs.begin(), segs.end(), [](const Segment& a, const Segment& b) {
    return a.key != b.key ? a.key > b.key : a.ball < b.ball;
  });
  const StartSurface start = start_surface(ray, segs, stats);
  for (const Segment& seg : segs) {
    LocalSurface centre;
    double a, b, roots[2];
    const int n = centre_roots(ray, seg, centre, a, b, roots, stats);
    if (n > 0) ++stats.pss_balls_tried;
    for (int i = 0; i < n; ++i) {
      if (start.skips(seg.t0 + roots[i], 2 * a * roots[i] + b > 0)) continue;
      LocalCrossing hit;
      double r0 = seg.t0 + roots[i];
      refine_start(ray, segs, seg, r0, stats);
      if (solve(ray, seg, r0, hit, stats) && hit.t > tmin && hit.t < tmax) return true;
    }
  }
  return false;
}

}  // namespace pss
