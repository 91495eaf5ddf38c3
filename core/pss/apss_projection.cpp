#include "core/pss/apss_projection.h"

namespace pss {

LocalSurface ApssProjector::fit(const Vec3& x, Neighbourhood& nb, FitUse) const {
  LocalSurface out;
  out.plane_passes = 1;
  const double h = params_.h, inv_h = 1.0 / h;
  ensure(x, nb);
  const Vec3 xr = x - nb.anchor;
  const double R2 = support2();
  // Sums over y_i = (p_i - x) / h, so the field is in units of h and well conditioned.
  double W = 0, pp = 0, pn = 0;
  Vec3 sp = Vec3::Zero(), sn = Vec3::Zero();
  int count = 0;
  for (size_t i = 0; i < nb.all.size; ++i) {
    const Vec3 r = nb.all.point(i) - xr;
    const double d2 = r.squaredNorm();
    if (d2 >= R2) continue;
    const double w = weight(d2);
    const Vec3 y = r * inv_h;
    const Vec3 ni = nb.all.normal(i);
    W += w;
    sp += w * y;
    sn += w * ni;
    pp += w * y.squaredNorm();
    pn += w * y.dot(ni);
    ++count;
  }
  if (count < 3 || !(W > 1e-300)) return out;
  const double den = pp - sp.dot(sp) / W;
  const double num = pn - sp.dot(sn) / W;
  const double uq = den > 1e-14 * W ? 0.5 * num / den : 0.0;
  const Vec3 ul = (sn - 2 * uq * sp) / W;
  const double uc = -(ul.dot(sp) + uq * pp) / W;
  const double gl = ul.norm();
  if (!(gl > 1e-12)) return out;

  // The sphere's point nearest x lies on the line through x along ul (the line through the
  // centre): solve uq s^2 + |ul| s + uc = 0 for the root nearest 0, in the stable form.
  const double disc = gl * gl - 4 * uq * uc;
  const double s = disc >= 0 ? -2 * uc / (gl + std::sqrt(disc)) : -uc / gl;
  const Vec3 g = ul / gl;

  out.kind = LocalSurface::Kind::sphere;
  out.origin = x;
  out.c = {uc, ul.x(), ul.y(), ul.z(), uq, 0.0};
  out.inv_h = inv_h;
  out.n = g;
  out.normal = g;
  out.offset = -s * h;
  out.projected = x + (s * h) * g;
  out.residual = 0;
  out.plane_passes = 1;
  return out;
}

}  // namespace pss
