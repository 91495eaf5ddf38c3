#include "core/pss/ball_cache.h"

#include "core/pss/mls_projection.h"

namespace pss {

namespace {

std::array<float, 3> to_float(const Vec3& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}
Vec3 to_double(const std::array<float, 3>& v) { return Vec3(v[0], v[1], v[2]); }

}  // namespace

CompactFit CompactFit::pack(const LocalSurface& fit, const Vec3& centre) {
  CompactFit out;
  out.kind = fit.kind;
  if (!fit.valid()) return out;
  if (fit.kind == LocalSurface::Kind::height) {
    out.along = static_cast<float>((fit.origin - centre).dot(fit.n));
    out.n = to_float(fit.n);
    out.axis = static_cast<uint8_t>(tangent_axis(fit.n));
  }
  for (size_t i = 0; i < out.c.size(); ++i) out.c[i] = static_cast<float>(fit.c[i]);
  return out;
}

LocalSurface CompactFit::unpack(const Vec3& centre, double inv_h) const {
  LocalSurface s;
  s.kind = kind;
  if (kind == LocalSurface::Kind::invalid) return s;
  s.origin = centre;
  s.inv_h = inv_h;
  for (size_t i = 0; i < c.size(); ++i) s.c[i] = c[i];
  if (kind == LocalSurface::Kind::height) {
    // The frame only has to be the one the coefficients were fitted in to float precision:
    // the fit's own axis on the float normal.
    s.n = to_double(n).normalized();
    tangent_frame(s.n, axis, s.u, s.v);
    s.origin += double(along) * s.n;
    s.projected = s.origin + s.c[0] * s.n;
    s.normal = (s.n - s.c[1] * inv_h * s.u - s.c[2] * inv_h * s.v).normalized();
  } else {
    s.projected = s.origin;
  }
  return s;
}

BallCache::BallCache(size_t balls) : slots_(balls), states_(new std::atomic<uint8_t>[balls]) {
  for (size_t i = 0; i < balls; ++i) states_[i].store(kEmpty, std::memory_order_relaxed);
}

size_t BallCache::filled() const {
  size_t n = 0;
  for (size_t i = 0; i < slots_.size(); ++i)
    if (states_[i].load(std::memory_order_acquire) == kReady) ++n;
  return n;
}

}  // namespace pss
