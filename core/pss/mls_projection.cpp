#include "core/pss/mls_projection.h"

#include "core/pss/simd.h"

#include <cmath>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace pss {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

Vec3 smallest_eigenvector(const Mat3& c) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(c);
  return es.eigenvectors().col(0);
}

// One inverse-iteration step from a nearby normal: the smallest eigenvalue of a surface
// patch's covariance is far below the others, so one step lands within roundoff of the
// eigenvector and costs a 3x3 solve instead of an eigen-decomposition. Returns false when the
// patch is not surface-like (no clear smallest eigenvalue); the caller then solves fully.
bool inverse_iteration(const Mat3& c, const Vec3& start, Vec3& out) {
  const double tr = c.trace();
  if (!(tr > 0)) return false;
  const Mat3 reg = c + Mat3::Identity() * (1e-15 * tr);
  const Vec3 y = reg.ldlt().solve(start);
  const double len = y.norm();
  if (!(len > 0) || !std::isfinite(len)) return false;
  out = y / len;
  return out.dot(c * out) <= 0.05 * tr;
}

}  // namespace

int tangent_axis(const Vec3& n) { return std::abs(n.x()) < 0.6 ? 0 : (std::abs(n.y()) < 0.6 ? 1 : 2); }

void tangent_frame(const Vec3& n, int axis, Vec3& u, Vec3& v) {
  u = Vec3::Unit(axis).cross(n).normalized();
  v = n.cross(u);
}

void tangent_frame(const Vec3& n, Vec3& u, Vec3& v) { tangent_frame(n, tangent_axis(n), u, v); }

// One plane pass's weighted moments of the neighbours around q.
struct MlsProjector::PlaneSums {
  double W = 0, sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
  Vec3 s1 = Vec3::Zero(), sn = Vec3::Zero();
  int count = 0;
};

namespace {

// The height polynomial over the plane (q, n) and its frame (u, v), in units of h.
struct HeightFit {
  Vec6 coef = Vec6::Zero();
  double residual = 0;
  bool solved = false;
  Eigen::LDLT<Mat6> ldlt;  // of the normal matrix, when solved
};

// Weighted least squares with the plane pass's weights in nb. The normal matrix of the
// monomials (1, x, y, x^2, xy, y^2) is made of the 15 weighted moments x^a y^b, a + b <= 4.
// False when the weights vanish. Too few or degenerate neighbours for a quadric give the
// plane alone (the weighted mean height), solved = false.
bool fit_height(const NeighbourArrays& pts, const Neighbourhood& nb, const Vec3& q, const Vec3& u, const Vec3& v, const Vec3& n,
                double inv_h, HeightFit& fit) {
  using namespace simd;
  // Per lane: 1 x y xx xy yy xxx xxy xyy yyy xxxx xxxy xxyy xyyy yyyy, then z z.x z.y z.xx
  // z.xy z.yy (the right-hand side) and zz.
  Vd acc[22] = {};
  Vm nonzero = {};
  const Vd qx = splat(q.x()), qy = splat(q.y()), qz = splat(q.z()), ih = splat(inv_h);
  const Vd ux = splat(u.x()), uy = splat(u.y()), uz = splat(u.z());
  const Vd vx = splat(v.x()), vy = splat(v.y()), vz = splat(v.z());
  const Vd nx = splat(n.x()), ny = splat(n.y()), nz = splat(n.z());
  const double *wp = nb.weights.data(), *xp = pts.px.data(), *yp = pts.py.data(), *zp = pts.pz.data();
  for (size_t i = 0; i < pts.padded(); i += kLanes) {
    const Vd w = load(wp + i);
    const Vd rx = load(xp + i) - qx, ry = load(yp + i) - qy, rz = load(zp + i) - qz;
    const Vd px = (rx * ux + ry * uy + rz * uz) * ih, py = (rx * vx + ry * vy + rz * vz) * ih;
    const Vd pz = rx * nx + ry * ny + rz * nz;
    const Vd xx = px * px, xy = px * py, yy = py * py;
    const Vd wx = w * px, wy = w * py, wxx = w * xx, wxy = w * xy, wyy = w * yy;
    acc[0] += w;
    acc[1] += wx;
    acc[2] += wy;
    acc[3] += wxx;
    acc[4] += wxy;
    acc[5] += wyy;
    acc[6] += wxx * px;
    acc[7] += wxx * py;
    acc[8] += wxy * py;
    acc[9] += wyy * py;
    acc[10] += wxx * xx;
    acc[11] += wxx * xy;
    acc[12] += wxx * yy;
    acc[13] += wxy * yy;
    acc[14] += wyy * yy;
    const Vd wz = w * pz;
    acc[15] += wz;
    acc[16] += wz * px;
    acc[17] += wz * py;
    acc[18] += wz * xx;
    acc[19] += wz * xy;
    acc[20] += wz * yy;
    acc[21] += wz * pz;
    nonzero += w != splat(0.0);
  }
  double mo[15];
  for (int k = 0; k < 15; ++k) mo[k] = sum(acc[k]);
  Vec6 bz;
  for (int k = 0; k < 6; ++k) bz[k] = sum(acc[15 + k]);
  const double W = mo[0], zz = sum(acc[21]);
  const int64_t count = simd::count(nonzero);
  Mat6 A;
  A << mo[0], mo[1], mo[2], mo[3], mo[4], mo[5],     //
      mo[1], mo[3], mo[4], mo[6], mo[7], mo[8],      //
      mo[2], mo[4], mo[5], mo[7], mo[8], mo[9],      //
      mo[3], mo[6], mo[7], mo[10], mo[11], mo[12],   //
      mo[4], mo[7], mo[8], mo[11], mo[12], mo[13],   //
      mo[5], mo[8], mo[9], mo[12], mo[13], mo[14];
  if (!(W > 1e-300)) return false;
  if (count >= 6) {
    fit.ldlt.compute(A);
    if (fit.ldlt.info() == Eigen::Success && fit.ldlt.isPositive() && fit.ldlt.rcond() > 1e-13) {
      fit.coef = fit.ldlt.solve(bz);
      fit.solved = fit.coef.allFinite();
    }
  }
  fit.residual = std::sqrt(std::max(0.0, zz - fit.coef.dot(bz)) / W);
  if (!fit.solved) {
    fit.coef.setZero();
    fit.coef[0] = bz[0] / W;
  }
  return true;
}

// The MLS surface is not the polynomial: it is the set of the polynomials' values at their
// own weight centres, rho = q + g_q(0) n, and g_q changes with q through the weights. Its
// slope at rho is therefore dg_q(0)/dq = (the polynomial's own slope) plus the derivative of
// the weighted least-squares solution with respect to the weight centre,
// M^-1 sum_i (dw_i/dq) m_i r_i (r_i the residuals), taken with the plane held still (the
// plane's own motion changes the slope only to second order). On the bunny the polynomial's
// own normal is 0.04 rad (median) off the surface's; cutting the ray with the corrected
// polynomial converges in about one projection fewer, and the shading normal is the
// surface's own.
void correct_slope(const NeighbourArrays& pts, const Neighbourhood& nb, const Vec3& q, const Vec3& u, const Vec3& v, const Vec3& n,
                   double h, HeightFit& fit) {
  const double inv_h = 1.0 / h;
  const Vec6& coef = fit.coef;
  Vec6 e0 = Vec6::Zero();
  e0[0] = 1;
  const Vec6 y = fit.ldlt.solve(e0);
  using namespace simd;
  Vd su = {}, sv = {};
  const Vd qx = splat(q.x()), qy = splat(q.y()), qz = splat(q.z()), ih = splat(inv_h);
  const Vd ux = splat(u.x()), uy = splat(u.y()), uz = splat(u.z());
  const Vd vx = splat(v.x()), vy = splat(v.y()), vz = splat(v.z());
  const Vd nx = splat(n.x()), ny = splat(n.y()), nz = splat(n.z());
  // A neighbour outside the support has weight and slope 0 (plane_sums), so it adds 0.
  const double *sp = nb.weight_slopes.data(), *xp = pts.px.data(), *yp = pts.py.data(), *zp = pts.pz.data();
  for (size_t i = 0; i < pts.padded(); i += kLanes) {
    const Vd rx = load(xp + i) - qx, ry = load(yp + i) - qy, rz = load(zp + i) - qz;
    const Vd px = (rx * ux + ry * uy + rz * uz) * ih, py = (rx * vx + ry * vy + rz * vz) * ih;
    const Vd pz = rx * nx + ry * ny + rz * nz;
    const Vd xx = px * px, xy = px * py, yy = py * py;
    const Vd ym = splat(y[0]) + splat(y[1]) * px + splat(y[2]) * py + splat(y[3]) * xx + splat(y[4]) * xy +
                  splat(y[5]) * yy;
    const Vd res = pz - (splat(coef[0]) + splat(coef[1]) * px + splat(coef[2]) * py + splat(coef[3]) * xx +
                         splat(coef[4]) * xy + splat(coef[5]) * yy);
    const Vd k = load(sp + i) * res * ym;
    su += k * px;
    sv += k * py;
  }
  const double sum_u = sum(su), sum_v = sum(sv);
  // d(d_i^2)/dq along u is -2 (p_i - q).u = -2 h px_i; in units of h for the coefficient.
  if (std::isfinite(sum_u) && std::isfinite(sum_v)) {
    fit.coef[1] += -2 * h * h * sum_u;
    fit.coef[2] += -2 * h * h * sum_v;
  }
}

}  // namespace

MlsProjector::PlaneSums MlsProjector::plane_sums(const NeighbourArrays& pts, Neighbourhood& nb, const Vec3& q,
                                                 const Vec3& n, bool agree) const {
  using namespace simd;
  const Vd agree_lo = splat(params_.normal_agreement - 0.25), agree_span = splat(0.5);
  // The weights are kept for the polynomial pass: its centre differs from the final q by
  // less than the plane's tolerance, and exp() is the largest single cost of a projection.
  // So are their derivatives with respect to d2 = |p_i - q|^2 (the normal-agreement factor
  // held fixed), for the fit's derivative with respect to q (correct_slope).
  const Vd qx = splat(q.x()), qy = splat(q.y()), qz = splat(q.z());
  const Vd mx = splat(n.x()), my = splat(n.y()), mz = splat(n.z());
  const Vd zero = splat(0.0), one = splat(1.0), R2 = splat(support2());
  // Per lane: W, s1 (3), xx xy xz yy yz zz, sn (3).
  Vd acc[13] = {};
  Vm inside = {};
  nb.weights.resize(pts.padded());
  nb.weight_slopes.resize(pts.padded());
  double *wp = nb.weights.data(), *sp = nb.weight_slopes.data();
  const double *xp = pts.px.data(), *yp = pts.py.data(), *zp = pts.pz.data();
  const double *nxp = pts.nx.data(), *nyp = pts.ny.data(), *nzp = pts.nz.data();
  for (size_t i = 0; i < pts.padded(); i += kLanes) {
    const Vd rx = load(xp + i) - qx, ry = load(yp + i) - qy, rz = load(zp + i) - qz;
    const Vd d2 = rx * rx + ry * ry + rz * rz;
    Vd w, dw;
    weights(d2, w, dw);
    Vm counted = d2 < R2;
    const Vd nx = load(nxp + i), ny = load(nyp + i), nz = load(nzp + i);
    if (agree) {
      const Vd a = (nx * mx + ny * my + nz * mz - agree_lo) / agree_span;
      const Vd f = select(a <= zero, zero, select(a < one, a * a * (splat(3.0) - splat(2.0) * a), one));
      counted &= a > zero;
      w *= f;
      dw *= f;
    }
    store(wp + i, w);
    store(sp + i, dw);
    const Vd wx = w * rx, wy = w * ry;
    acc[0] += w;
    acc[1] += wx;
    acc[2] += wy;
    acc[3] += w * rz;
    acc[4] += wx * rx;
    acc[5] += wx * ry;
    acc[6] += wx * rz;
    acc[7] += wy * ry;
    acc[8] += wy * rz;
    acc[9] += w * rz * rz;
    acc[10] += w * nx;
    acc[11] += w * ny;
    acc[12] += w * nz;
    inside += counted;
  }
  PlaneSums s;
  s.W = sum(acc[0]);
  s.s1 = Vec3(sum(acc[1]), sum(acc[2]), sum(acc[3]));
  s.sxx = sum(acc[4]);
  s.sxy = sum(acc[5]);
  s.sxz = sum(acc[6]);
  s.syy = sum(acc[7]);
  s.syz = sum(acc[8]);
  s.szz = sum(acc[9]);
  s.sn = Vec3(sum(acc[10]), sum(acc[11]), sum(acc[12]));
  s.count = static_cast<int>(count(inside));
  return s;
}

namespace {

// The points of `all` within `radius` of centre, into `near` (in order).
void compact_near(const NeighbourArrays& all, const Vec3& centre, double radius, NeighbourArrays& near) {
  near.far = all.far;
  near.reserve_points(all.size);
  const double r2 = radius * radius;
  size_t k = 0;
  for (size_t i = 0; i < all.size; ++i) {
    const double dx = all.px[i] - centre.x(), dy = all.py[i] - centre.y(), dz = all.pz[i] - centre.z();
    if (dx * dx + dy * dy + dz * dz >= r2) continue;
    near.px[k] = all.px[i], near.py[k] = all.py[i], near.pz[k] = all.pz[i];
    near.nx[k] = all.nx[i], near.ny[k] = all.ny[i], near.nz[k] = all.nz[i];
    ++k;
  }
  near.finish(k);
}

}  // namespace

bool MlsProjector::fit_plane(const Vec3& x, Neighbourhood& nb, double tol, PlaneFit& out) const {
  Vec3& xr = out.xr;
  Vec3& q = out.q;
  Vec3& n = out.n;
  ensure(x, nb);
  xr = x - nb.anchor;
  q = xr;
  n = Vec3::UnitZ();
  bool have_n = false;
  // Every pass runs over the points near q only (the others have weight 0 while q stays
  // within kNearMargin h of where they were picked; the gathered set reaches ~1 h farther).
  const NeighbourArrays* pts = &nb.all;
  Vec3 near_centre = Vec3::Zero();
  const double margin = kNearMargin * params_.h;
  // The plane iteration always starts from q = x (the paper's definition, which makes rho a
  // function of x alone). No warm start from an earlier fit: starting q on a nearby plane
  // saves about one plane iteration but lands on a different fixed point where two sheets
  // share a support (bunny: 609 hits up to 0.4 h from their own cold projection), and even
  // lending only the normal to the first pass moved a few converged hits by up to 8e-4 h.
  const bool agreement = params_.normal_agreement > -1.25;
  for (int it = 0; it < params_.max_plane_iterations; ++it) {
    if (!nb.covers(nb.anchor + q, params_.support())) {
      const Vec3 qa = nb.anchor + q;
      gather(qa, params_.support() + params_.ball(), nb);
      xr = x - nb.anchor;
      q = qa - nb.anchor;
      pts = &nb.all;
    }
    if (pts == &nb.all || (q - near_centre).norm() > margin) {
      near_centre = q;
      compact_near(nb.all, q, params_.support() + margin, nb.near);
      pts = &nb.near;
    }
    // Normal agreement not in the first pass: its normal is not yet this fit's own.
    const PlaneSums s = plane_sums(*pts, nb, q, n, agreement && it > 0);
    out.passes = it + 1;
    out.points = pts;
    if (s.count < 3 || !(s.W > 1e-300)) return false;  // outside the support
    const Vec3 mean = s.s1 / s.W;
    Mat3 cov;
    cov << s.sxx, s.sxy, s.sxz, s.sxy, s.syy, s.syz, s.sxz, s.syz, s.szz;
    cov = cov / s.W - mean * mean.transpose();

    Vec3 nn;
    if (!have_n || !inverse_iteration(cov, n, nn)) nn = smallest_eigenvector(cov);
    const double side = s.sn.squaredNorm() > 0 ? nn.dot(s.sn) : nn.dot(n);
    if (side < 0) nn = -nn;
    const Vec3 qn = xr - (xr - (q + mean)).dot(nn) * nn;
    const double dq = (qn - q).norm();
    const double dn = have_n ? (nn - n).norm() : kInfinity;
    q = qn;
    n = nn;
    have_n = true;
    // With normal agreement the first pass is provisional: at least one more follows.
    if (dq < tol && dn * params_.h < tol && (!agreement || it > 0)) break;
  }
  return true;
}

LocalSurface MlsProjector::fit(const Vec3& x, Neighbourhood& nb, FitUse use) const {
  LocalSurface out;
  PlaneFit plane;
  // A projection's plane converges to a small fraction of epsilon, with a floor at roundoff
  // level of the cloud's scale; a seed's to kSeedPlaneTolerance h (projector.h; measured on
  // the phong bunny: about 3.4 plane passes per centre fit instead of 5.0, the same projections).
  const double tol = std::max(0.5 * params_.eps(), 1e-15 * params_.h);
  const double seed_tol = std::max(tol, kSeedPlaneTolerance * params_.h);
  const bool have_plane = fit_plane(x, nb, use == FitUse::seed ? seed_tol : tol, plane);
  out.plane_passes = plane.passes;
  if (!have_plane) return out;
  const Vec3 &xr = plane.xr, &q = plane.q, &n = plane.n;
  Vec3 u, v;
  tangent_frame(n, u, v);
  const double h = params_.h, inv_h = 1.0 / h;
  HeightFit height;
  if (!fit_height(*plane.points, nb, q, u, v, n, inv_h, height)) return out;
  if (height.solved) correct_slope(*plane.points, nb, q, u, v, n, h, height);
  const Vec6& coef = height.coef;

  out.kind = LocalSurface::Kind::height;
  out.origin = nb.anchor + q;
  out.u = u;
  out.v = v;
  out.n = n;
  for (int i = 0; i < 6; ++i) out.c[static_cast<size_t>(i)] = coef[i];
  out.inv_h = inv_h;
  const double s = (xr - q).dot(n);
  out.offset = s - coef[0];
  out.projected = out.origin + coef[0] * n;
  out.normal = (n - coef[1] * inv_h * u - coef[2] * inv_h * v).normalized();
  out.residual = height.residual;
  return out;
}

}  // namespace pss
