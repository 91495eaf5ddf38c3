#include "core/pss/mls_projection.h"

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

void tangent_frame(const Vec3& n, Vec3& u, Vec3& v) {
  const Vec3 a = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : (std::abs(n.y()) < 0.6 ? Vec3::UnitY() : Vec3::UnitZ());
  u = a.cross(n).normalized();
  v = n.cross(u);
}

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
bool fit_height(const Neighbourhood& nb, const Vec3& q, const Vec3& u, const Vec3& v, const Vec3& n,
                double inv_h, HeightFit& fit) {
  double mo[15] = {};  // 1 x y xx xy yy xxx xxy xyy yyy xxxx xxxy xxyy xyyy yyyy
  Vec6 bz = Vec6::Zero();
  double W = 0, zz = 0;
  int count = 0;
  for (size_t i = 0; i < nb.points.size(); ++i) {
    const double w = nb.weights[i];
    if (w == 0) continue;
    const Vec3 r = nb.points[i] - q;
    const double px = r.dot(u) * inv_h, py = r.dot(v) * inv_h, pz = r.dot(n);
    const double xx = px * px, xy = px * py, yy = py * py;
    mo[0] += w;
    mo[1] += w * px;
    mo[2] += w * py;
    mo[3] += w * xx;
    mo[4] += w * xy;
    mo[5] += w * yy;
    mo[6] += w * xx * px;
    mo[7] += w * xx * py;
    mo[8] += w * xy * py;
    mo[9] += w * yy * py;
    mo[10] += w * xx * xx;
    mo[11] += w * xx * xy;
    mo[12] += w * xx * yy;
    mo[13] += w * xy * yy;
    mo[14] += w * yy * yy;
    const double wz = w * pz;
    bz[0] += wz;
    bz[1] += wz * px;
    bz[2] += wz * py;
    bz[3] += wz * xx;
    bz[4] += wz * xy;
    bz[5] += wz * yy;
    W += w;
    zz += wz * pz;
    ++count;
  }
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
void correct_slope(const Neighbourhood& nb, const Vec3& q, const Vec3& u, const Vec3& v, const Vec3& n,
                   double h, HeightFit& fit) {
  const double inv_h = 1.0 / h;
  const Vec6& coef = fit.coef;
  Vec6 e0 = Vec6::Zero();
  e0[0] = 1;
  const Vec6 y = fit.ldlt.solve(e0);
  double su = 0, sv = 0;
  for (size_t i = 0; i < nb.points.size(); ++i) {
    if (nb.weights[i] == 0 || nb.weight_slopes[i] == 0) continue;
    const Vec3 r = nb.points[i] - q;
    const double px = r.dot(u) * inv_h, py = r.dot(v) * inv_h, pz = r.dot(n);
    const double xx = px * px, xy = px * py, yy = py * py;
    const double ym = y[0] + y[1] * px + y[2] * py + y[3] * xx + y[4] * xy + y[5] * yy;
    const double res = pz - (coef[0] + coef[1] * px + coef[2] * py + coef[3] * xx + coef[4] * xy + coef[5] * yy);
    const double k = nb.weight_slopes[i] * res * ym;
    su += k * px;
    sv += k * py;
  }
  // d(d_i^2)/dq along u is -2 (p_i - q).u = -2 h px_i; in units of h for the coefficient.
  if (std::isfinite(su) && std::isfinite(sv)) {
    fit.coef[1] += -2 * h * h * su;
    fit.coef[2] += -2 * h * h * sv;
  }
}

}  // namespace

MlsProjector::PlaneSums MlsProjector::plane_sums(Neighbourhood& nb, const Vec3& q, const Vec3& n,
                                                 bool agree) const {
  const double agree_lo = params_.normal_agreement - 0.25, agree_span = 0.5;
  const double R2 = support2();
  // The weights are kept for the polynomial pass: its centre differs from the final q by
  // less than the plane's tolerance, and exp() is the largest single cost of a projection.
  // So are their derivatives with respect to d2 = |p_i - q|^2 (the normal-agreement factor
  // held fixed), for the fit's derivative with respect to q (correct_slope).
  std::vector<double>& ws = nb.weights;
  std::vector<double>& wd = nb.weight_slopes;
  const size_t m = nb.points.size();
  ws.resize(m);
  wd.resize(m);
  PlaneSums s;
  for (size_t i = 0; i < m; ++i) {
    const Vec3 r = nb.points[i] - q;
    const double d2 = r.squaredNorm();
    if (d2 >= R2) {
      ws[i] = 0;
      continue;
    }
    double dw;
    double w = weight(d2, dw);
    if (agree) {
      const double a = (nb.normals[i].dot(n) - agree_lo) / agree_span;
      if (a <= 0) {
        ws[i] = 0;
        continue;
      }
      if (a < 1) {
        const double f = a * a * (3 - 2 * a);
        w *= f;
        dw *= f;
      }
    }
    ws[i] = w;
    wd[i] = dw;
    s.W += w;
    s.s1 += w * r;
    s.sxx += w * r.x() * r.x();
    s.sxy += w * r.x() * r.y();
    s.sxz += w * r.x() * r.z();
    s.syy += w * r.y() * r.y();
    s.syz += w * r.y() * r.z();
    s.szz += w * r.z() * r.z();
    s.sn += w * nb.normals[i];
    ++s.count;
  }
  return s;
}

bool MlsProjector::fit_plane(const Vec3& x, Neighbourhood& nb, Vec3& xr, Vec3& q, Vec3& n) const {
  // Convergence of the plane's fixed point: a small fraction of the projection epsilon, with
  // a floor at roundoff level of the cloud's scale.
  const double tol = std::max(0.5 * params_.eps(), 1e-15 * params_.h);
  ensure(x, nb);
  xr = x - nb.anchor;
  q = xr;
  n = Vec3::UnitZ();
  bool have_n = false;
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
    }
    // Normal agreement not in the first pass: its normal is not yet this fit's own.
    const PlaneSums s = plane_sums(nb, q, n, agreement && it > 0);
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

LocalSurface MlsProjector::fit(const Vec3& x, Neighbourhood& nb) const {
  LocalSurface out;
  Vec3 xr, q, n;
  if (!fit_plane(x, nb, xr, q, n)) return out;
  Vec3 u, v;
  tangent_frame(n, u, v);
  const double h = params_.h, inv_h = 1.0 / h;
  HeightFit height;
  if (!fit_height(nb, q, u, v, n, inv_h, height)) return out;
  if (height.solved) correct_slope(nb, q, u, v, n, h, height);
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
