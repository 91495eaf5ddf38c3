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

void NeighbourArrays::reserve_points(size_t n) {
  const size_t padded = (n + simd::kLanes - 1) / simd::kLanes * simd::kLanes;
  for (std::vector<double>* a : {&px, &py, &pz, &nx, &ny, &nz}) a->resize(padded);
}

void NeighbourArrays::finish(size_t n) {
  size = n;
  reserve_points(n);
  for (size_t i = n; i < padded(); ++i) {
    px[i] = py[i] = pz[i] = far;
    nx[i] = ny[i] = nz[i] = 0;
  }
}

void Projector::gather(const Vec3& centre, double radius, Neighbourhood& nb) const {
  tree_.radius_search(centre, radius, nb.indices);
  nb.anchor = centre;
  nb.radius = radius;
  NeighbourArrays& a = nb.all;
  // Padding: far outside the support of any centre within the gathered sphere, yet at the
  // neighbourhood's own scale, so its powers in the polynomial's moments stay finite.
  a.far = 1e3 * std::max(radius, params_.support());
  a.reserve_points(nb.indices.size());
  for (size_t i = 0; i < nb.indices.size(); ++i) {
    const Vec3& p = points_[nb.indices[i]];
    const Vec3& n = normals_[nb.indices[i]];
    a.px[i] = p.x() - centre.x();
    a.py[i] = p.y() - centre.y();
    a.pz[i] = p.z() - centre.z();
    a.nx[i] = n.x();
    a.ny[i] = n.y();
    a.nz[i] = n.z();
  }
  a.finish(nb.indices.size());
  nb.near.size = 0;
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
