#include "core/pss/projector.h"

#include <cmath>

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
  nb.points.resize(nb.indices.size());
  nb.normals.resize(nb.indices.size());
  for (size_t i = 0; i < nb.indices.size(); ++i) {
    nb.points[i] = points_[nb.indices[i]] - centre;
    nb.normals[i] = normals_[nb.indices[i]];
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
