#include "core/pss/intersector.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/crossing.h"
#include "core/pss/intersector_scratch.h"

namespace pss {

namespace {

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

void PssIntersector::segments(const Ray& ray, double t0, double t1, Scratch& s) const {
  std::vector<Segment>& out = s.segs;
  out.clear();
  balls_.collect(ray, t0, t1, s.ids);
  const double br = params_.ball();
  const double dd = ray.dir.squaredNorm();
  for (uint32_t id : s.ids) {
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

void PssIntersector::ball_neighbours(uint32_t ball, Scratch& s) const {
  // One neighbour search per ball covers every projection inside it. The list must be a pure
  // function of the ball (same anchor, same radius, hence the same points in the same order):
  // then every fit is bitwise the same whichever thread or ray computes it. A fit that had to
  // re-gather elsewhere moved the anchor, so the check includes it.
  const double radius = params_.support() + params_.ball() * 1.25;
  if (s.nb_ball == ball && s.nb_owner == serial_ && s.nb.anchor == centres_[ball] && s.nb.radius == radius) return;
  projector_.gather(centres_[ball], radius, s.nb);
  s.nb_ball = ball;
  s.nb_owner = serial_;
}

LocalSurface PssIntersector::centre_fit(uint32_t ball, Scratch& s, TraceStats& stats) const {
  bool hit = false;
  LocalSurface fit = cache_.get(
      ball, centres_[ball], 1.0 / params_.h,
      [&] {
        ball_neighbours(ball, s);
        LocalSurface computed = projector_.fit(centres_[ball], s.nb, FitUse::seed);
        stats.pss_plane_passes += static_cast<uint64_t>(computed.plane_passes);
        return computed;
      },
      hit);
  ++(hit ? stats.pss_cache_hits : stats.pss_cache_misses);
  return fit;
}

namespace {

// The latest iterates on either side of the surface (f = offset > 0 outside, < 0 inside):
// once both exist they bracket a root of the continuous f(t), and every later iterate is
// kept inside the bracket, so the iteration cannot cycle.
struct Bracket {
  double t_out = 0, f_out = 0, t_in = 0, f_in = 0;
  bool have_out = false, have_in = false;
  int kept_out = 0, kept_in = 0;  // iterations an end of the bracket survived (Illinois)

  void add(double t, double f) {
    if (f > 0) {
      t_out = t, f_out = f, have_out = true, kept_out = 0, ++kept_in;
    } else {
      t_in = t, f_in = f, have_in = true, kept_in = 0, ++kept_out;
    }
  }
  bool closed() const { return have_out && have_in; }
  // tn when it lies inside the bracket; else regula falsi on the bracket, with Illinois'
  // halving of an end that stays put, so the bracket shrinks superlinearly from both sides.
  double keep_inside(double tn, bool& replaced) const {
    const double lo = std::min(t_out, t_in), hi = std::max(t_out, t_in);
    replaced = !(tn > lo && tn < hi);
    if (!replaced) return tn;
    const double fo = kept_out >= 2 ? 0.5 * f_out : f_out;
    const double fi = kept_in >= 2 ? 0.5 * f_in : f_in;
    tn = t_out - fo * (t_in - t_out) / (fi - fo);
    if (!(tn > lo && tn < hi)) tn = 0.5 * (lo + hi);
    return tn;
  }
};

// The map t -> (root of the fit at ray(t)) converges linearly; a secant step on
// F(t) = root(t) - t through the last two iterates (Aitken's delta-squared on the first
// three, Steffensen-like afterwards) makes it superlinear and turns 2-cycles into their
// midpoint.
struct Secant {
  double tp = 0, Fp = 0;  // the previous iterate and its step
  bool have_prev = false;

  // The next iterate from t, whose fit's root is tn, kept within [t0, t1].
  double step(double t, double tn, double t0, double t1) {
    const double F = tn - t;
    if (have_prev && F != Fp) {
      const double ts = t - F * (t - tp) / (F - Fp);
      if (std::isfinite(ts) && ts >= t0 && ts <= t1) tn = ts;
    }
    have_prev = true;
    tp = t;
    Fp = F;
    return tn;
  }
};

}  // namespace

bool PssIntersector::solve(const Ray& ray, const Segment& seg, double t_start, LocalCrossing& hit, Scratch& s,
                           TraceStats& stats) const {
  ball_neighbours(seg.ball, s);
  const double eps = params_.eps();
  double t = t_start;
  Bracket bracket;
  Secant secant;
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
    stats.pss_plane_passes += static_cast<uint64_t>(fit.plane_passes);
    if (!fit.valid()) break;
    if (std::abs(fit.offset) < eps) {
      converged = true;
      last = fit;
      break;
    }
    bracket.add(t, fit.offset);
    if (bracket.closed()) limit = 2 * params_.max_iterations;
    // Cut the ray with this fit, parametrised around the current point for precision, and
    // keep the root nearest the current point inside the ball.
    double a, b, c, roots[2];
    fit.ray_quadratic(x, ray.dir, a, b, c);
    const int n = quadratic_roots_in(a, b, c, seg.t0 - t, seg.t1 - t, roots);
    double tn = kInfinity;
    if (n > 0) {
      tn = secant.step(t, t + (n == 2 && std::abs(roots[1]) < std::abs(roots[0]) ? roots[1] : roots[0]), seg.t0,
                       seg.t1);
    } else if (!bracket.closed()) {
      break;  // the iterate leaves the ball: it holds no crossing of its own
    }
    if (bracket.closed()) {
      bool replaced;
      tn = bracket.keep_inside(tn, replaced);
      if (replaced) secant.have_prev = false;  // the secant history no longer describes the iterates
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

void PssIntersector::refine_start(const Ray& ray, const Segment& seg, double& r, Scratch& s,
                                  TraceStats& stats) const {
  const Vec3 x0 = ray.at(r);
  uint32_t best = seg.ball;
  double best_d2 = (centres_[seg.ball] - x0).squaredNorm();
  for (const Segment& o : s.segs) {
    const double d2 = (centres_[o.ball] - x0).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = o.ball;
    }
  }
  if (best == seg.ball) return;
  const LocalSurface near = centre_fit(best, s, stats);
  if (!near.valid()) return;
  double a, b, c, roots[2];
  near.ray_quadratic(x0, ray.dir, a, b, c);
  const int n = quadratic_roots_in(a, b, c, seg.t0 - r, seg.t1 - r, roots);
  if (n == 0) return;
  r += (n == 2 && std::abs(roots[1]) < std::abs(roots[0])) ? roots[1] : roots[0];
}

bool PssIntersector::find_missing(const Ray& ray, double lo, double hi, bool entering, LocalCrossing& hit,
                                  Scratch& s, TraceStats& stats) const {
  // Sign of each overlapping ball's centre polynomial at the middle of its segment (inside
  // (lo, hi)), in order along the ray.
  const std::vector<Segment>& segs = s.segs;
  std::vector<Scratch::Probe>& probes = s.probes;
  probes.clear();
  for (size_t i = 0; i < segs.size(); ++i) {
    const Segment& g = segs[i];
    if (g.t1 <= lo || g.t0 >= hi) continue;
    const LocalSurface f = centre_fit(g.ball, s, stats);
    if (!f.valid()) continue;
    const double tm = std::clamp(0.5 * (g.t0 + g.t1), lo, hi);
    double a, b, c;
    f.ray_quadratic(ray.at(tm), ray.dir, a, b, c);
    probes.push_back({tm, c > 0, i});
  }
  std::sort(probes.begin(), probes.end(),
            [](const Scratch::Probe& a, const Scratch::Probe& b) { return a.t < b.t; });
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
    if (solve(ray, span, t_start, hit, s, stats) && hit.entering == entering && hit.t > lo && hit.t < hi)
      return true;
  }
  return false;
}

bool PssIntersector::inside_at_first_ball(const Ray& ray, Scratch& s, TraceStats& stats) const {
  if (s.segs.empty()) return false;
  double first = s.segs.front().t0;
  for (const Segment& g : s.segs) first = std::min(first, g.t0);
  s.start_nb.radius = -1;  // gathered afresh: the fit is a function of the point alone
  const LocalSurface at = projector_.fit(ray.at(first), s.start_nb);
  ++stats.pss_projections;
  stats.pss_plane_passes += static_cast<uint64_t>(at.plane_passes);
  return at.valid() && at.offset < 0;
}

int PssIntersector::centre_roots(const Ray& ray, const Segment& seg, double& a, double& b, double roots[2],
                                 Scratch& s, TraceStats& stats) const {
  const LocalSurface centre = centre_fit(seg.ball, s, stats);
  if (!centre.valid()) return 0;
  double c;
  centre.ray_quadratic(ray.at(seg.t0), ray.dir, a, b, c);
  return quadratic_roots_in(a, b, c, 0, seg.t1 - seg.t0, roots);
}

PssIntersector::StartSurface PssIntersector::start_surface(const Ray& ray, Scratch& s, TraceStats& stats) const {
  StartSurface start;
  const Vec3& o = ray.origin;
  if (s.segs.size() < 2 || (o.array() < bounds_.lo.array()).any() || (o.array() > bounds_.hi.array()).any())
    return start;
  const double len = ray.dir.norm();
  if (ray.leaves) {
    // The ray leaves one of this surface's crossings: a point within epsilon of its own
    // projection, so the probe below would find the origin on the surface, with that
    // crossing's orientation unless the ray grazes it (then the probe decides).
    const double cosine = ray.leaves->local_normal.dot(ray.dir) / len;
    if (std::abs(cosine) >= 0.05) {
      start.skip_to = 0.1 * params_.h / len;
      start.exiting = cosine > 0;
      return start;
    }
  }
  s.start_nb.radius = -1;  // gathered afresh around the origin, as every projection of a point
  const LocalSurface at = projector_.fit(o, s.start_nb);
  ++stats.pss_projections;
  stats.pss_plane_passes += static_cast<uint64_t>(at.plane_passes);
  if (at.valid() && std::abs(at.offset) < kStartSurface * params_.eps()) {
    start.skip_to = 0.1 * params_.h / len;
    start.exiting = at.normal.dot(ray.dir) > 0;
  }
  return start;
}

bool PssIntersector::prepare(const Ray& ray, double tmin, double tmax, double& tb0, double& tb1, Scratch& s,
                             TraceStats& stats) const {
  if (!(ray.dir.squaredNorm() > 0) || bounds_.empty() || !clip_box(bounds_, ray, tmin, kInfinity, tb0, tb1))
    return false;
  const bool start_in_box = tb0 <= tmin;
  if (!start_in_box && tb0 > tmax) return false;  // nothing in range, and the start is outside
  ++stats.pss_rays;
  segments(ray, tb0, tb1, s);
  std::sort(s.segs.begin(), s.segs.end(), [](const Segment& a, const Segment& b) { return a.t0 < b.t0; });
  stats.pss_balls_crossed += s.segs.size();
  return true;
}

bool PssIntersector::trace(const Ray& ray, double tmin, double tmax, bool first_only, std::vector<LocalCrossing>* out,
                           Scratch& s, TraceStats& stats) const {
  double tb0, tb1;
  if (!prepare(ray, tmin, tmax, tb0, tb1, s, stats)) return false;
  const bool start_in_box = tb0 <= tmin;
  const StartSurface start = first_only ? StartSurface{} : start_surface(ray, s, stats);
  ball_crossings(ray, first_only ? tmin : tmax, start, s, stats);
  // The state is known where the ray enters the box (outside) and leaves it (outside).
  if (!first_only && !start_in_box && !params_.open_surface) repair_alternation(ray, tb0, tb1, s, stats);

  // The start state: outside when the start is outside the balls' box, else from the first
  // crossing (an exit first means the ray started inside). An open scan has no outside to
  // speak of: its "inside" is the half-space behind the sheet (like POV-Ray's disc), which
  // reaches beyond the box, so a ray from behind meets an exit first and must keep it, or
  // the sheet is invisible from its back.
  const bool inside = (start_in_box || params_.open_surface) && !s.found.empty() && !s.found.front().entering;
  if (out) keep_alternating(s.found, inside, tmin, tmax, tb1 < tmax, *out);
  return inside;
}

void PssIntersector::ball_crossings(const Ray& ray, double need_to, const StartSurface& start, Scratch& s,
                                    TraceStats& stats) const {
  std::vector<LocalCrossing>& found = s.found;
  found.clear();
  double first_t = kInfinity;
  for (const Segment& seg : s.segs) {
    // Past the range and past the first crossing: nothing left that can change the answer.
    if (seg.t0 > need_to && seg.t0 > first_t) break;
    const size_t before = found.size();
    crossings_in_ball(ray, seg, start, s, stats);
    for (size_t i = before; i < found.size(); ++i) first_t = std::min(first_t, found[i].t);
  }
  std::sort(found.begin(), found.end(), by_t);
}

void PssIntersector::crossings_in_ball(const Ray& ray, const Segment& seg, const StartSurface& start, Scratch& s,
                                       TraceStats& stats) const {
  const double match = 0.25 * params_.h / ray.dir.norm();  // same crossing seen from another ball
  double a, b, roots[2];
  const int n = centre_roots(ray, seg, a, b, roots, s, stats);
  bool tried = false;
  for (int i = 0; i < n; ++i) {
    const double r = seg.t0 + roots[i];
    const bool exiting = 2 * a * roots[i] + b > 0;
    if (start.skips(r, exiting)) continue;
    bool known = false;
    for (const LocalCrossing& f : s.found)
      if (f.entering != exiting && std::abs(f.t - r) < match) known = true;
    if (known) continue;
    tried = true;
    LocalCrossing hit;
    double r0 = r;
    refine_start(ray, seg, r0, s, stats);
    if (solve(ray, seg, r0, hit, s, stats)) s.found.push_back(hit);
  }
  if (tried) ++stats.pss_balls_tried;
}

// Outside before tb0 and after tb1: a crossing that repeats the state means one of the other
// kind was missed before it; a ray that would end inside missed its last exit.
void PssIntersector::repair_alternation(const Ray& ray, double tb0, double tb1, Scratch& s,
                                        TraceStats& stats) const {
  std::vector<LocalCrossing>& found = s.found;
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
    if (find_missing(ray, prev_t, hi, !state, hit, s, stats)) {
      found.insert(found.begin() + static_cast<std::ptrdiff_t>(i), hit);
      state = hit.entering;
      prev_t = hit.t;
      continue;  // found[i] is now the repeated crossing again: re-examined next round
    }
    if (at_end) break;
    state = found[i].entering;  // give up on this gap; keep_alternating drops the repeat
    prev_t = found[i].t;
  }
}

// Keeps the crossings that change the state: duplicates of one crossing from overlapping
// balls, and isolated spurious ones, drop out, so the list alternates.
void PssIntersector::keep_alternating(const std::vector<LocalCrossing>& found, bool inside, double tmin,
                                      double tmax, bool ends_in_range, std::vector<LocalCrossing>& out) const {
  const size_t first_out = out.size();
  for (const LocalCrossing& f : found) {
    if (f.entering == inside) continue;
    inside = f.entering;
    if (f.t > tmin && f.t < tmax) out.push_back(f);
  }
  // The ray leaves the box within range, so around a solid it must end outside: a lone last
  // entry, whose exit the repair did not find, is dropped so that CSG sees a closed solid. An
  // open scan keeps it: that is where the ray meets the sheet. first_hit() keeps it too (an
  // entry is an entry, as on a mesh): near the bunny's open base such entries are mostly real
  // (docs/performance.md, "First hit"), but a CSG list must alternate.
  if (!params_.open_surface && inside && ends_in_range && out.size() > first_out && out.back().entering)
    out.pop_back();
}

bool PssIntersector::intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                               ThreadContext& ctx) const {
  return trace(ray, tmin, tmax, false, &out, ctx.scratch.get<Scratch>(), ctx.stats);
}

bool PssIntersector::inside(const Vec3& p, ThreadContext& ctx) const {
  if ((p.array() < bounds_.lo.array()).any() || (p.array() > bounds_.hi.array()).any()) return false;
  Scratch& s = ctx.scratch.get<Scratch>();
  // Near the surface, the surface's own definition: the sign of its implicit function (its
  // offset from its projection). Rays cannot tell there where the cloud has holes (the
  // bunny's open base): the implicit surface closes a hole, but its zero set there lies
  // beyond every ball, where the intersector finds no crossing, so a ray from a point just
  // outside can enter through the hole unseen and meet an exit first.
  s.start_nb.radius = -1;  // gathered afresh: the fit is a function of p alone
  const LocalSurface at = projector_.fit(p, s.start_nb);
  ++ctx.stats.pss_projections;
  ctx.stats.pss_plane_passes += static_cast<uint64_t>(at.plane_passes);
  if (at.valid() && std::abs(at.offset) < kInsideByOffset * params_.h) return at.offset < 0;
  // Three fixed directions away from the axes (axis-aligned scans hit lattice-like clouds
  // along their rows); a majority vote rides over a single ray slipping through a pinhole.
  static const Vec3 dirs[3] = {Vec3(0.5773, 0.5774, 0.5775).normalized(),
                               Vec3(-0.7071, 0.1, 0.7).normalized(), Vec3(0.2, -0.95, 0.25).normalized()};
  int votes = 0;
  for (int i = 0; i < 3; ++i) {
    if (trace({p, dirs[i]}, 0, 0, true, nullptr, s, ctx.stats)) ++votes;
    if (votes == 2 || votes + (2 - i) < 2) break;
  }
  return votes >= 2;
}

bool PssIntersector::occluded(const Ray& ray, double tmin, double tmax, ThreadContext& ctx) const {
  double tb0, tb1;
  if (!(ray.dir.squaredNorm() > 0) || bounds_.empty() || !clip_box(bounds_, ray, tmin, tmax, tb0, tb1))
    return false;
  if (!std::isfinite(tb1)) return false;
  Scratch& s = ctx.scratch.get<Scratch>();
  TraceStats& stats = ctx.stats;
  ++stats.pss_rays;
  segments(ray, tb0, tb1, s);
  stats.pss_balls_crossed += s.segs.size();
  // (Br - d)/Br is largest for the balls whose centre is nearest the ray: those most likely
  // to hold a surface crossing inside their segment.
  const double br = params_.ball();
  for (Segment& g : s.segs) g.key = (br - g.key) / br;
  std::sort(s.segs.begin(), s.segs.end(), [](const Segment& a, const Segment& b) {
    return a.key != b.key ? a.key > b.key : a.ball < b.ball;
  });
  const StartSurface start = start_surface(ray, s, stats);
  for (const Segment& seg : s.segs) {
    double a, b, roots[2];
    const int n = centre_roots(ray, seg, a, b, roots, s, stats);
    if (n > 0) ++stats.pss_balls_tried;
    for (int i = 0; i < n; ++i) {
      if (start.skips(seg.t0 + roots[i], 2 * a * roots[i] + b > 0)) continue;
      LocalCrossing hit;
      double r0 = seg.t0 + roots[i];
      refine_start(ray, seg, r0, s, stats);
      if (solve(ray, seg, r0, hit, s, stats) && hit.t > tmin && hit.t < tmax) return true;
    }
  }
  return false;
}

}  // namespace pss
