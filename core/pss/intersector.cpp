#include "core/pss/intersector.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace pss {

namespace {

// Per-thread scratch: no allocation per ray once warm.
struct Scratch {
  std::vector<uint32_t> ids;
  std::vector<LocalCrossing> found;
  Neighbourhood nb;
  uint32_t nb_ball = UINT32_MAX;  // the ball whose neighbours nb holds
  uint64_t nb_owner = 0;           // ... of which intersector (serial, never reused)
};
thread_local Scratch tls;
struct D0Hist {
  std::atomic<uint64_t> bins[12] = {};
  ~D0Hist() {
    if (!std::getenv("PSS_DEBUG")) return;
    std::fprintf(stderr, "d0/h log10 bins (<=-11 .. >=0):");
    for (int i = 0; i < 12; ++i) std::fprintf(stderr, " %d:%llu", -11 + i, (unsigned long long)bins[i].load());
    std::fprintf(stderr, "\n");
  }
} d0hist;
struct CStats {
  std::mutex m;
  std::vector<double> c, r;
  ~CStats() {
    if (!std::getenv("PSS_DEBUG") || c.empty()) return;
    std::sort(c.begin(), c.end());
    std::sort(r.begin(), r.end());
    auto pc = [](std::vector<double>& v, double q) { return v[std::min(v.size() - 1, size_t(q * double(v.size())))]; };
    std::fprintf(stderr, "C=e2 h/(e0 e1): n %zu  p50 %.3g p99 %.3g p99.9 %.3g max %.3g\n", c.size(), pc(c, .5), pc(c, .99), pc(c, .999), c.back());
    std::fprintf(stderr, "R=e2 e0/e1^2: p50 %.3g p99 %.3g p99.9 %.3g max %.3g\n", pc(r, .5), pc(r, .99), pc(r, .999), r.back());
  }
} cstats;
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
      ball,
      [&] {
        ball_neighbours(ball);
        static const int cproj = std::getenv("PSS_CPROJ") ? std::atoi(std::getenv("PSS_CPROJ")) : 0;
        LocalSurface f = projector_.fit(centres_[ball], tls.nb, nullptr);
        for (int i = 0; i < cproj && f.valid(); ++i) {
          const LocalSurface g = projector_.fit(f.projected, tls.nb, &f);
          if (!g.valid()) break;
          f = g;
        }
        return f;
      },
      hit);
  ++(hit ? stats.pss_cache_hits : stats.pss_cache_misses);
  return fit;
}

bool PssIntersector::solve(const Ray& ray, const Segment& seg, const LocalSurface& start, double t_start,
                           LocalCrossing& hit, TraceStats& stats) const {
  Scratch& s = tls;
  ball_neighbours(seg.ball);
  const double eps = params_.eps();
  double t = t_start;
  LocalSurface prev = start;
  double best_d = kInfinity, best_t = t;
  Vec3 best_n = Vec3::Zero();
  double tp = 0, Fp = 0;  // the previous iterate and its step
  bool have_prev = false;
  int proj = 0;
  bool converged = false;
  static const bool dbg = std::getenv("PSS_DEBUG") != nullptr;
  double dseq[64]; double tseq[64];
  for (int k = 0; k < params_.max_iterations; ++k) {
    const Vec3 x = ray.at(t);
    const LocalSurface fit = projector_.fit(x, s.nb, &prev);
    if (k < 64) { dseq[k] = fit.offset; tseq[k] = t; }
    static FILE* dump2 = std::getenv("PSS_DUMP2") ? std::fopen(std::getenv("PSS_DUMP2"), "w") : nullptr;
    if (dump2 && k >= 2 && k < 64) {
      static std::mutex dm;
      std::lock_guard<std::mutex> lock(dm);
      std::fprintf(dump2, "%d %.6e %.6e %.6e\n", k, std::abs(dseq[k-2]) / params_.h, std::abs(dseq[k-1]) / params_.h, std::abs(dseq[k]) / params_.h);
    }
    if (dbg && k == 0 && fit.valid()) {
      const double l = std::log10(std::abs(fit.offset) / params_.h + 1e-300);
      d0hist.bins[std::clamp(int(std::ceil(l)) + 11, 0, 11)]++;
    }
    ++proj;
    ++stats.pss_projections;
    if (!fit.valid()) break;
    const double d = std::abs(fit.offset);
    if (d < best_d) {
      best_d = d;
      best_t = t;
      best_n = fit.normal;
    }
    if (d < eps) {
      converged = true;
      break;
    }
    // Cut the ray with this fit, parametrised around the current point for precision, and
    // keep the root nearest the current point inside the ball.
    double a, b, c, roots[2];
    fit.ray_quadratic(x, ray.dir, a, b, c);
    const int n = quadratic_roots_in(a, b, c, seg.t0 - t, seg.t1 - t, roots);
    if (n == 0) break;
    double tn = t + (n == 2 && std::abs(roots[1]) < std::abs(roots[0]) ? roots[1] : roots[0]);
    // The map t -> (root of the fit at ray(t)) converges linearly; a secant step on
    // F(t) = root(t) - t through the last two iterates (Aitken's delta-squared on the first
    // three, Steffensen-like afterwards) makes it superlinear and turns 2-cycles into their
    // midpoint.
    const double F = tn - t;
    if (have_prev && F != Fp) {
      const double ts = t - F * (t - tp) / (F - Fp);
      if (std::isfinite(ts) && ts >= seg.t0 && ts <= seg.t1) {
        tp = t;
        Fp = F;
        t = ts;
        prev = fit;
        continue;
      }
    }
    have_prev = true;
    tp = t;
    Fp = F;
    t = tn;
    prev = fit;
  }
  if (dbg && converged && proj >= 3) {
    const double e0 = std::abs(dseq[proj - 3]), e1 = std::abs(dseq[proj - 2]), e2 = std::abs(dseq[proj - 1]);
    std::lock_guard<std::mutex> lock(cstats.m);
    cstats.c.push_back(e2 * params_.h / (e0 * e1));
    cstats.r.push_back(e2 * e0 / (e1 * e1));
    static FILE* dump = std::getenv("PSS_DUMP") ? std::fopen(std::getenv("PSS_DUMP"), "w") : nullptr;
    if (dump) std::fprintf(dump, "%d %.6e %.6e %.6e\n", proj, e0 / params_.h, e1 / params_.h, e2 / params_.h);
  }
  if (dbg && converged && (seg.ball % 997) == 0) {
      std::fprintf(stderr, "OK ball %u:", seg.ball);
      for (int k = 0; k < proj && k < 64; ++k) std::fprintf(stderr, " [%.3e %.3e]", (tseq[k]-tseq[0])/params_.h, dseq[k]/params_.h);
      std::fprintf(stderr, "\n");
  }
  if (!converged) {
    // Only a ball that used up its iterations is stalled; one whose iterate left it (or left
    // the support) holds no crossing of its own.
    if (proj < params_.max_iterations) return false;
    ++stats.pss_non_converged;
    if (dbg) {
      std::fprintf(stderr, "STALL ray o=(%.6f %.6f) ball %u:", ray.origin.x(), ray.origin.y(), seg.ball);
      for (int k = 0; k < proj && k < 64; ++k) std::fprintf(stderr, " [%.3e %.3e]", (tseq[k]-tseq[0])/params_.h, dseq[k]/params_.h);
      std::fprintf(stderr, "\n");
    }
    if (!(best_d < params_.stall_accept * params_.h)) return false;
  }
  hit.t = best_t;
  hit.normal = best_n;
  hit.entering = best_n.dot(ray.dir) < 0;
  hit.surface_id = 0;
  ++stats.pss_hits;
  ++stats.pss_projections_per_hit[static_cast<size_t>(std::min(proj, TraceStats::kProjHistogram - 1))];
  return true;
}

void PssIntersector::refine_start(const Ray& ray, const std::vector<Segment>& segs, const Segment& seg,
                                  double& r, LocalSurface& start, TraceStats& stats) const {
  static const double blend = std::getenv("PSS_BLEND") ? std::atof(std::getenv("PSS_BLEND")) : 0;
  static const int rounds = std::getenv("PSS_ROUNDS") ? std::atoi(std::getenv("PSS_ROUNDS")) : 1;
  if (blend > 0) {
    const double s2 = 1.0 / (blend * blend * params_.h * params_.h);
    const double len = ray.dir.norm();
    for (int round = 0; round < rounds; ++round) {
      const Vec3 x0 = ray.at(r);
      double W = 0, T = 0, bw = -1;
      for (const Segment& o : segs) {
        const double d2 = (centres_[o.ball] - x0).squaredNorm();
        if (d2 * s2 > 9) continue;
        const LocalSurface f = centre_fit(o.ball, stats);
        if (!f.valid()) continue;
        double a, b, c, roots[2];
        f.ray_quadratic(x0, ray.dir, a, b, c);
        const double win = 0.5 * params_.h / len;
        const int n = quadratic_roots_in(a, b, c, -win, win, roots);
        if (n == 0) continue;
        const double dr = (n == 2 && std::abs(roots[1]) < std::abs(roots[0])) ? roots[1] : roots[0];
        const double dd2 = (centres_[o.ball] - ray.at(r + dr)).squaredNorm();
        const double w = std::exp(-dd2 * s2);
        W += w;
        T += w * dr;
        if (w > bw) { bw = w; start = f; }
      }
      if (W > 0) r += T / W;
    }
    r = std::clamp(r, seg.t0, seg.t1);
    return;
  }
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
  start = near;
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
  for (const Segment& seg : segs) {
    // Past the range and past the first crossing: nothing left that can change the answer.
    if (seg.t0 > need_to && seg.t0 > first_t) break;
    const LocalSurface centre = centre_fit(seg.ball, stats);
    if (!centre.valid()) continue;
    double a, b, c, roots[2];
    const Vec3 x0 = ray.at(seg.t0);
    centre.ray_quadratic(x0, ray.dir, a, b, c);
    const int n = quadratic_roots_in(a, b, c, 0, seg.t1 - seg.t0, roots);
    bool tried = false;
    for (int i = 0; i < n; ++i) {
      const double r = seg.t0 + roots[i];
      const bool exiting = 2 * a * roots[i] + b > 0;
      bool known = false;
      for (const LocalCrossing& f : found)
        if (f.entering != exiting && std::abs(f.t - r) < match) known = true;
      if (known) continue;
      tried = true;
      LocalCrossing hit;
      double r0 = r;
      LocalSurface start = centre;
      refine_start(ray, segs, seg, r0, start, stats);
      if (solve(ray, seg, start, r0, hit, stats)) {
        found.push_back(hit);
        first_t = std::min(first_t, hit.t);
      }
    }
    if (tried) ++stats.pss_balls_tried;
  }
  std::sort(found.begin(), found.end(), [](const LocalCrossing& a, const LocalCrossing& b) { return a.t < b.t; });

  // The start state: outside when the start is outside the balls' box, else from the first
  // crossing (an exit first means the ray started inside).
  bool inside = start_in_box && !found.empty() && !found.front().entering;
  const bool start_state = inside;
  if (out) {
    // Keep the crossings that change the state: duplicates of one crossing from overlapping
    // balls, and isolated spurious ones, drop out, so the list alternates.
    size_t first_out = out->size();
    for (const LocalCrossing& f : found) {
      if (f.entering == inside) continue;
      inside = f.entering;
      if (f.t > tmin && f.t < tmax) out->push_back(f);
    }
    // The ray leaves the box within range, so it must end outside: a lone last entry is spurious.
    if (inside && tb1 < tmax && out->size() > first_out && out->back().entering) out->pop_back();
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
  for (const Segment& seg : segs) {
    const LocalSurface centre = centre_fit(seg.ball, stats);
    if (!centre.valid()) continue;
    double a, b, c, roots[2];
    const Vec3 x0 = ray.at(seg.t0);
    centre.ray_quadratic(x0, ray.dir, a, b, c);
    const int n = quadratic_roots_in(a, b, c, 0, seg.t1 - seg.t0, roots);
    if (n > 0) ++stats.pss_balls_tried;
    for (int i = 0; i < n; ++i) {
      LocalCrossing hit;
      double r0 = seg.t0 + roots[i];
      LocalSurface start = centre;
      refine_start(ray, segs, seg, r0, start, stats);
      if (solve(ray, seg, start, r0, hit, stats) && hit.t > tmin && hit.t < tmax) return true;
    }
  }
  return false;
}

}  // namespace pss
