// Patterns: functions from a point to a value in [0,1] (continuous patterns such as bozo,
// gradient, wood) or to an entry number (list patterns such as checker, hexagon, brick), with
// the modifiers every pattern shares (transforms, turbulence, warps, wave shape, frequency,
// phase), as POV-Ray 3.7 defines them (reference manual r3_4, "Patterns").
//
// A Pattern is immutable once built and shared by every thread; evaluation allocates nothing.
#pragma once

#include <memory>
#include <vector>

#include "core/math.h"
#include "core/thread_context.h"
#include "core/transform.h"

namespace pss {

// Where a pattern is evaluated: the world point, and what some patterns read besides it.
struct PatternPoint {
  Vec3 p = Vec3::Zero();        // world space
  Vec3 normal = Vec3::Zero();   // shading normal, unperturbed (slope, aoi); zero when unknown
  Vec3 ray_dir = Vec3::Zero();  // direction of the incoming ray (aoi); zero when unknown
  bool has_uv = false;          // the surface has uv coordinates (sphere, box, torus): u, v
  double u = 0, v = 0;
};

// POV-Ray's turbulence: noise summed over octaves, each octave's amplitude times omega and
// frequency times lambda.
struct Turbulence {
  Vec3 amount = Vec3::Zero();
  int octaves = 6;
  double omega = 0.5;
  double lambda = 2.0;
  bool active() const { return (amount.array() != 0).any(); }
};

// warp { ... }: a remapping of pattern space. POV-Ray applies warps and the transforms
// written between them in the order written (r3_4 "Warp"): a transform written before or
// between warps is a Transform entry here; the transforms after the last warp (and the
// owners' transforms) are PatternModifiers::space. The point mapping therefore runs from
// `space` back through the list, last entry first (measured: `gradient x warp { repeat x }
// scale 2` repeats every 2 units, `gradient x scale 2 warp { repeat x }` every unit).
struct Warp {
  enum class Kind { Turbulence, Repeat, BlackHole, Cylindrical, Spherical, Toroidal, Planar, Transform };
  Kind kind = Kind::Turbulence;
  Transform transform;    // Transform: pattern-forward, like PatternModifiers::space
  Turbulence turbulence;  // Turbulence
  // Repeat: the cell vector (one non-zero component), offset and flip per cell.
  Vec3 direction = Vec3::Zero(), offset = Vec3::Zero(), flip = Vec3::Zero();
  // BlackHole.
  Vec3 center = Vec3::Zero();
  double radius = 1, strength = 1, falloff = 2;
  bool inverse = false;
  Vec3 repeat = Vec3::Zero(), jitter = Vec3::Zero();  // black_hole's own repeat and turbulence
  // Cylindrical, Spherical, Toroidal, Planar.
  Vec3 orientation = Vec3(0, 0, 1);
  double dist_exp = 0, major_radius = 1;
  double plane_distance = 0;  // Planar: warp { planar <normal>, distance } (normal in orientation)
};

// Default: the pattern's own default wave (triangle for marble, wood, spiral1 and spiral2,
// ramp otherwise);
// the parser leaves it unless a wave keyword is written.
enum class WaveType { Ramp, Triangle, Sine, Scallop, Cubic, Poly, Default };

// What every pattern may carry besides its own parameters.
struct PatternModifiers {
  Transform space;          // pattern space -> world: the pattern's (and its owners') transforms
  Turbulence turbulence;    // the pattern's own 'turbulence' keyword (classic turbulence)
  std::vector<Warp> warps;  // warp { } blocks (and Transform entries) in the order written
  WaveType wave = WaveType::Default;
  double wave_exponent = 1;  // poly_wave exponent
  double frequency = 1, phase = 0;
  // 1, 2 or 3. POV-Ray 3.7's default is 2 (measured: bozo without noise_generator renders
  // the same pixels as noise_generator 2, not 3; r3_4 "Noise Generators" says so too).
  int noise_generator = 2;
  // uv_mapping: the pattern reads <u, v, 0> where the surface has uv coordinates (else the
  // point, as POV-Ray does on a plane), and the object's transforms do not move it.
  bool uv_mapping = false;
};

// One pattern's own computation, made by a factory of the pattern registry
// (parser/texture/pattern_registry.cpp) from the pattern's own parameters.
class PatternFunction {
 public:
  virtual ~PatternFunction() = default;
  // The pattern at a point of pattern space (transforms and warps already applied), before
  // frequency, phase and wave shaping: in [0,1] for a continuous pattern (gradient returns
  // its negative side unwrapped, as POV-Ray does; Pattern wraps it), the entry number
  // (0 .. list_size()-1) for a list pattern. Receives the modifiers because some patterns
  // (agate, marble, wood, spiral1/2, ...) use the classic turbulence in their own way.
  virtual double value(const Vec3& p, const PatternPoint& at, const PatternModifiers& m,
                       ThreadContext& ctx) const = 0;
  // Entries of a list pattern (checker 2, hexagon 3, brick 2, square 4, triangular 6, ...);
  // 0 for a continuous pattern.
  virtual int list_size() const { return 0; }
  // Whether the pattern applies the classic turbulence itself (in value()); otherwise Pattern
  // applies it as the last step of the point mapping, after every warp and transform
  // (measured: `gradient x turbulence 0.3 warp { repeat x }` stays periodic in x).
  virtual bool handles_turbulence() const { return false; }
  // The wave a pattern uses when no wave keyword is written (marble, wood, spirals: triangle).
  virtual WaveType default_wave() const { return WaveType::Ramp; }
  // Patterns whose normal POV-Ray computes by a formula of its own rather than from the
  // slope of value() (bumps, dents, ripples, waves, wrinkles, facets): the perturbed normal
  // for a pattern-space point and normal, with the bump amount. nullopt-like: false when the
  // generic slope-based perturbation applies.
  virtual bool perturb_normal(const Vec3& p, const PatternModifiers& m, double amount, Vec3& n,
                              ThreadContext& ctx) const {
    (void)p, (void)m, (void)amount, (void)n, (void)ctx;
    return false;
  }
};

class Pattern {
 public:
  Pattern() = default;
  Pattern(std::shared_ptr<const PatternFunction> fn, PatternModifiers mods)
      : fn_(std::move(fn)), mods_(std::move(mods)) {}

  // The value a map looks up: [0,1] after turbulence, warps, frequency, phase and wave.
  double value(const PatternPoint& at, ThreadContext& ctx) const;
  // The same value at a point already in pattern space (what pattern_point() returns): the
  // slope of a normal is sampled around the warped point, as POV-Ray does.
  double value_at(const Vec3& pattern_p, const PatternPoint& at, ThreadContext& ctx) const;
  // A list pattern's entry number at the point.
  int index(const PatternPoint& at, ThreadContext& ctx) const;
  // The point in pattern space: uv or the world point, the inverse of `space`, the warps
  // (last written first), then classic turbulence.
  Vec3 pattern_point(const PatternPoint& at, ThreadContext& ctx) const;

  bool is_list() const { return fn_ && fn_->list_size() > 0; }
  int list_size() const { return fn_ ? fn_->list_size() : 0; }
  const PatternFunction* function() const { return fn_.get(); }
  const PatternModifiers& modifiers() const { return mods_; }
  PatternModifiers& modifiers() { return mods_; }

 private:
  std::shared_ptr<const PatternFunction> fn_;
  PatternModifiers mods_;
};

}  // namespace pss
