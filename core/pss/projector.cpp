#include "core/pss/projector.h"

#include <algorithm>
#include <cmath>

#include "core/pss/simd.h"

#include "core/pss/apss_projection.h"
#include "core/pss/mls_projection.h"

namespace pss {

Projector::Projector(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                     const PointKdTree& tree, const PssParams& params)
    : points_(points),
      normals_(normals),
      tree_(tree),
      params_(params),
      support2_(params.support() * params.support()),
      inv_h2_(1.0 / (params.h * params.h)) {
  if (params.weight == WeightKind::gaussian) {
    tail_ = std::exp(-params.cutoff * params.cutoff);
    tail_at_ = 1 + params.cutoff * params.cutoff;
  }
}

void Projector::gather(const Vec3& centre, double radius, Neighbourhood& nb) const {
  tree_.radius_search(centre, radius, nb.indices);
  nb.anchor = centre;
  nb.radius = radius;
  nb.size = nb.indices.size();
  const size_t padded = (nb.size + simd::kLanes - 1) / simd::kLanes * simd::kLanes;
  // Padding: far outside the support of any centre within the gathered sphere, yet at the
  // neighbourhood's own scale, so its powers in the polynomial's moments stay finite.
  const double far = 1e3 * std::max(radius, params_.support());
  for (std::vector<double>* a : {&nb.px, &nb.py, &nb.pz}) a->resize(padded, far);
  for (std::vector<double>* a : {&nb.nx, &nb.ny, &nb.nz}) a->resize(padded, 0.0);
  nb.weights.resize(padded);
  nb.weight_slopes.resize(padded);
  for (size_t i = 0; i < nb.size; ++i) {
    const Vec3& p = points_[nb.indices[i]];
    const Vec3& n = normals_[nb.indices[i]];
    nb.px[i] = p.x() - centre.x();
    nb.py[i] = p.y() - centre.y();
    nb.pz[i] = p.z() - centre.z();
    nb.nx[i] = n.x();
    nb.ny[i] = n.y();
    nb.nz[i] = n.z();
  }
  for (size_t i = nb.size; i < padded; ++i) {
    nb.px[i] = nb.py[i] = nb.pz[i] = far;
    nb.nx[i] = nb.ny[i] = nb.nz[i] = 0;
  }
}

LocalSurface Projector::fit(const Vec3& x) const {
  Neighbourhood nb;
  return fit(x, nb);
}

std::unique_ptr<Projector> make_projector(const std::vector<Vec3>& points,
                                          const std::vector<Vec3>& normals,
                                          const PointKdTree& tree, const PssParams& params) {
  if (params.projection == ProjectionKind::apss)
    return std::make_unique<ApssProjector>(points, normals, tree, params);
  return std::make_unique<MlsProjector>(points, normals, tree, params);
}

}  // namespace pss
