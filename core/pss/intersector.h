// The ray / point-set-surface intersector of Adamson & Alexa (2003), sections 4-5, extended
// to report every crossing of a closed solid (for CSG) instead of the first hit only.
//
// A ray collects the balls (radius Br around each point) it crosses, sorted by entry. In each
// ball the ray is cut with the ball centre's cached polynomial, and that root refined with the
// cached polynomial of the crossed ball nearest to it (the first guess),
// then: project the point, stop if the projection distance is below epsilon, else cut the ray
// with the polynomial fitted at that point, inside the ball's segment (the region of trust),
// and repeat; a ball whose iterates leave its segment contributes nothing. The iterates are
// accelerated by secant steps (Aitken's delta-squared on the first three). Once two iterates
// lie on opposite sides of the surface (signed offset f = n.(x - rho(x))) they bracket a root
// and later iterates are kept inside the bracket (regula falsi with Illinois' halving when
// the polynomial step leaves it), so a ball cannot 2-cycle. Bounded: max_iterations
// projections per ball (twice that once bracketed); a ball that uses them up counts as
// non-converged and gives no crossing. A crossing is always a point within epsilon of its own
// projection: no stalled "best point" is ever returned.
//
// Crossings of one surface found from overlapping balls appear once: a ball's centre root is
// not iterated when a crossing of the same orientation was already found within h/4 of it
// along the ray, and a final sweep keeps only crossings that alternate entry/exit. Where the
// state is known (outside before and after the balls' box) a break in the alternation is
// first repaired by find_missing().
//
// Counting (TraceStats): pss_projections counts every MLS/APSS projection the intersector
// evaluates, for hits and for balls that gave none (iterations that left their ball,
// stalled balls, find_missing's attempts, the start-surface probe), so
// pss_projections / pss_hits is the honest cost per hit. The histogram
// pss_projections_per_hit counts, per converged crossing, the projections of the ball that
// produced it. The cached ball-centre fits are not projections of a ray: they are counted
// as pss_cache_misses (computed) and pss_cache_hits (reused).
#pragma once

#include <cstdint>
#include <vector>

#include "core/math.h"
#include "core/pss/ball_cache.h"
#include "core/pss/ball_hierarchy.h"
#include "core/pss/projector.h"
#include "core/shape.h"

namespace pss {

class PssIntersector {
 public:
  // All references must outlive the intersector; `cache` is filled as rays need it.
  PssIntersector(const std::vector<Vec3>& centres, const Projector& projector,
                 const BallHierarchy& balls, BallCache& cache);

  // Crossings in (tmin, tmax), sorted, alternating entry/exit; returns whether ray.at(tmin)
  // is inside. Object space; ray.dir need not be unit length. ray.leaves, when set, is one of
  // this surface's crossings, at the ray's origin (see start_surface). Counts go to
  // ctx.stats; the buffers are ctx's scratch.
  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext& ctx) const;

  // The first crossing intersect() would return for the same arguments, or false when it
  // would return none, without the work intersect() does past it: the balls are walked front
  // to back and the walk stops at that crossing (see intersector_first_hit.cpp). Unlike
  // intersect(), it keeps a lone last entry whose exit was missed, and a first exit of a ray
  // from outside that came in through a hole of the scan beyond the balls. For rays that need
  // only the nearest hit (camera, reflected and refracted rays of a point set outside CSG).
  bool first_hit(const Ray& ray, double tmin, double tmax, LocalCrossing& hit, ThreadContext& ctx) const;

  // Any crossing in (tmin, tmax)? Balls are tried nearest-to-the-ray first, ordered by
  // (Br - d)/Br with d the distance of the ball's centre from the ray; stops at the first hit.
  // When the ray starts on the surface (a shadow ray), centre roots within h/10 of it with
  // that crossing's orientation are skipped: they are the start surface itself.
  bool occluded(const Ray& ray, double tmin, double tmax, ThreadContext& ctx) const;

  // Inside test. Within kInsideByOffset h of the surface (p's offset from its projection):
  // the sign of the implicit function, as the crossings' orientations follow it. Farther
  // away: the state at the start of rays from p (majority of three fixed directions), i.e.
  // whether the first crossing is an exit.
  static constexpr double kInsideByOffset = 0.75;
  bool inside(const Vec3& p, ThreadContext& ctx) const;

  // Balls grown by Br: nothing of the surface lies outside.
  const AABB& bounds() const { return bounds_; }

 private:
  struct Segment {
    uint32_t ball;
    double t0, t1;  // the ray's parameter range inside the ball
    double key;     // sort key
  };
  // A thread's buffers (intersector_scratch.h), kept in its ThreadContext's scratch.
  struct Scratch;
  // first_hit()'s incremental form of the sweeps that end trace() (intersector_first_hit.cpp).
  struct FirstHitSweep;
  static bool by_t(const LocalCrossing& a, const LocalCrossing& b) { return a.t < b.t; }

  // Shared start of every ray query: the ray's stretch [tb0, tb1] in the balls' box (false
  // when nothing of the surface can lie in (tmin, tmax) and the start is outside) and its
  // segments in the balls, sorted by entry, into s.segs. Counts the ray.
  bool prepare(const Ray& ray, double tmin, double tmax, double& tb0, double& tb1, Scratch& s,
               TraceStats& stats) const;

  // Balls met by the ray within [t0, t1], with exact segments clipped to it, into s.segs.
  void segments(const Ray& ray, double t0, double t1, Scratch& s) const;
  LocalSurface centre_fit(uint32_t ball, Scratch& s, TraceStats& stats) const;
  // Roots (offsets from seg.t0, within the segment) of the ray with the ball's cached centre
  // polynomial, whose ray quadratic is a t^2 + b t + c; 0 when the centre fit is invalid.
  int centre_roots(const Ray& ray, const Segment& seg, double& a, double& b, double roots[2], Scratch& s,
                   TraceStats& stats) const;
  // Makes the thread's neighbourhood hold exactly the ball's neighbours.
  void ball_neighbours(uint32_t ball, Scratch& s) const;
  // Iterates from t_start inside seg; on convergence fills `hit` and returns true.
  bool solve(const Ray& ray, const Segment& seg, double t_start, LocalCrossing& hit, Scratch& s,
             TraceStats& stats) const;
  // A better first guess than the root r of seg's centre fit: the root of the fit of the
  // crossed ball whose centre is nearest ray.at(r) (a centre polynomial has the surface's
  // value and slope at its centre's projection and errs like distance^2 away from it; the
  // better start saves 0.2 projections per hit on the bunny). Costs cache lookups, no
  // projection.
  void refine_start(const Ray& ray, const Segment& seg, double& r, Scratch& s, TraceStats& stats) const;
  // A crossing of the given orientation in (lo, hi) that the ball-by-ball search missed (it
  // broke the entry/exit alternation): where the cached centre polynomials of consecutive
  // crossed balls change sign along the ray, the iteration is started between them, over the
  // union of their segments. Costs projections only on such rays (rare: grazing crossings of
  // steep, sparsely sampled parts, where no ball's own centre root falls inside its segment).
  bool find_missing(const Ray& ray, double lo, double hi, bool entering, LocalCrossing& hit, Scratch& s,
                    TraceStats& stats) const;
  // Whether the implicit function (the offset from the projection, one fresh projection) says
  // the ray is inside where it enters its first ball: then a first exit with no entry found
  // before it was entered through a hole beyond the balls (first_hit keeps such an exit).
  bool inside_at_first_ball(const Ray& ray, Scratch& s, TraceStats& stats) const;
  // A secondary or shadow ray usually starts on this very surface (its origin is a hit, and
  // tmin a hair past it). Every ball around its start then has a centre root just after tmin
  // that iterates back to the start, leaves the ball and fails. Centre roots within h/10 of
  // the start with the orientation of that crossing are that crossing (another one of the
  // same orientation would need an opposite one in between, a sheet thinner than h/10), and
  // are not iterated. The ray says when it leaves one of this surface's crossings
  // (Ray::leaves): its normal gives the orientation, unless the ray grazes it. Otherwise (or
  // grazing) one projection of the origin tells whether it lies on the surface (within
  // kStartSurface epsilon), and its normal the orientation. Not for inside(), whose rays
  // start anywhere.
  static constexpr double kStartSurface = 10;
  struct StartSurface {
    double skip_to = -kInfinity;
    bool exiting = false;
    bool skips(double t, bool root_exiting) const { return t < skip_to && root_exiting == exiting; }
  };
  StartSurface start_surface(const Ray& ray, Scratch& s, TraceStats& stats) const;
  // Shared by intersect() and inside(): with first_only, stops at the first crossing.
  bool trace(const Ray& ray, double tmin, double tmax, bool first_only, std::vector<LocalCrossing>* out,
             Scratch& s, TraceStats& stats) const;
  // trace()'s sections: the crossings of each crossed ball into s.found, sorted (up to the
  // first crossing past need_to); the repair of the entry/exit alternation between the box's
  // ends tb0 and tb1; and the sweep that keeps the crossings that change the state.
  void ball_crossings(const Ray& ray, double need_to, const StartSurface& start, Scratch& s,
                      TraceStats& stats) const;
  // One ball's crossings (from its centre roots not yet known from other balls), appended to
  // s.found unsorted.
  void crossings_in_ball(const Ray& ray, const Segment& seg, const StartSurface& start, Scratch& s,
                         TraceStats& stats) const;
  void repair_alternation(const Ray& ray, double tb0, double tb1, Scratch& s, TraceStats& stats) const;
  void keep_alternating(const std::vector<LocalCrossing>& found, bool inside, double tmin, double tmax,
                        bool ends_in_range, std::vector<LocalCrossing>& out) const;

  const std::vector<Vec3>& centres_;
  const Projector& projector_;
  const BallHierarchy& balls_;
  BallCache& cache_;
  PssParams params_;
  AABB bounds_;
  uint64_t serial_;  // identifies this intersector's neighbours in a thread's scratch
};

}  // namespace pss
