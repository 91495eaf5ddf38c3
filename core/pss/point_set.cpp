// make_point_set: the scene-language face of point set surfaces.
#include "core/pss/point_set.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>

#include "core/pointcloud/load.h"
#include "core/pointcloud/normals.h"
#include "core/pss/point_set_shape.h"

namespace pss {

// Above this length of the mean unit normal, a cloud is taken to be an open scan.
constexpr double kOpenSurfaceMeanNormal = 0.25;

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// At the cloud's extreme points along each axis an outward normal points away from the
// cloud; inward if at least 5 of those 6 points disagree.
bool normals_point_inward(const PointCloud& cloud) {
  int inward = 0;
  for (int axis = 0; axis < 3; ++axis) {
    size_t lo = 0, hi = 0;
    for (size_t i = 1; i < cloud.points.size(); ++i) {
      if (cloud.points[i][axis] < cloud.points[lo][axis]) lo = i;
      if (cloud.points[i][axis] > cloud.points[hi][axis]) hi = i;
    }
    inward += cloud.normals[lo][axis] > 0;
    inward += cloud.normals[hi][axis] < 0;
  }
  return inward >= 5;
}

}  // namespace

SharedPointSet::SharedPointSet(std::shared_ptr<const PointSetShape> s) : s_(std::move(s)) {}
bool SharedPointSet::intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                               ThreadContext& ctx) const {
  return s_->intersect(ray, tmin, tmax, out, ctx);
}
bool SharedPointSet::first_hit(const Ray& ray, double tmin, double tmax, LocalCrossing& hit,
                               ThreadContext& ctx) const {
  return s_->first_hit(ray, tmin, tmax, hit, ctx);
}
bool SharedPointSet::occluded(const Ray& ray, double tmin, double tmax, ThreadContext& ctx) const {
  return s_->occluded(ray, tmin, tmax, ctx);
}
bool SharedPointSet::inside(const Vec3& p) const { return s_->inside(p); }
AABB SharedPointSet::bounds() const { return s_->bounds(); }
const char* SharedPointSet::name() const { return s_->name(); }

namespace {

// Surfaces made so far, with the warnings their statement gave (repeated for every statement
// that shares one, so each names its own location). An entry lives as long as a scene holds it.
struct MadeSurface {
  std::weak_ptr<const PointSetShape> shape;
  std::vector<std::string> warnings;
};
std::mutex made_mutex;
std::map<std::string, MadeSurface> made;

// What makes two statements the same surface: the file as it is on disk now, and every option.
std::string surface_key(const std::string& path, const PssParams& p, const std::string& normals) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  const auto time = std::filesystem::last_write_time(path, ec);
  std::ostringstream k;
  k.precision(17);
  k << std::filesystem::absolute(path, ec).string() << '\n'
    << size << ' ' << time.time_since_epoch().count() << ' ' << p.h << ' ' << p.ball_radius << ' ' << p.precision
    << ' ' << int(p.projection) << ' ' << int(p.weight) << ' ' << normals;
  return k.str();
}

// The point_set keywords' values, checked (see make_point_set).
PssParams read_params(const ShapeArgs& args) {
  PssParams p;
  if (auto v = args.keyword_number("feature_size")) {
    if (!(*v > 0) || !std::isfinite(*v)) throw ShapeError("feature_size must be positive, got " + num(*v));
    p.h = *v;
  }
  if (auto v = args.keyword_number("sphere_radius")) {
    if (!(*v > 0.5 && *v <= 1)) throw ShapeError("sphere_radius must lie in (0.5, 1], got " + num(*v));
    p.ball_radius = *v;
  }
  if (auto v = args.keyword_number("precision")) {
    if (!(*v > 0 && *v <= 0.1)) throw ShapeError("precision must lie in (0, 0.1], got " + num(*v));
    p.precision = *v;
  }
  if (auto w = args.keyword_word("projection")) {
    if (*w == "mls") p.projection = ProjectionKind::mls;
    else if (*w == "apss") p.projection = ProjectionKind::apss;
    else throw ShapeError("projection must be mls or apss, got " + *w);
  }
  if (auto w = args.keyword_word("weight")) {
    if (*w == "gaussian") p.weight = WeightKind::gaussian;
    else if (*w == "wendland") p.weight = WeightKind::wendland;
    else throw ShapeError("weight must be gaussian or wendland, got " + *w);
  }
  return p;
}

// Outward normals of a closed surface cancel out (the bunny's mean normal has length 0.04);
// those of one range scan all face the scanner (bun000: about 0.8). True: an open surface.
template <class Warn>
bool orient_normals(PointCloud& cloud, const std::string& file, const Warn& warn) {
  Vec3 normal_sum = Vec3::Zero();
  for (const Vec3& n : cloud.normals) normal_sum += n;
  const double mean_normal = normal_sum.norm() / double(cloud.normals.size());
  if (mean_normal > kOpenSurfaceMeanNormal) {
    warn(file + ": its normals do not enclose a volume (mean normal length " + num(mean_normal) +
         "): rendered as an open surface, not a solid");
    return true;
  }
  if (normals_point_inward(cloud)) {
    // A closed surface seen with inward normals is the complement of the solid: from outside,
    // every ray would start "inside" it and nothing would show.
    for (Vec3& n : cloud.normals) n = -n;
    warn(file + ": its normals point inward; flipped them");
  }
  return false;
}

// A feature size beyond the cloud makes every ball hold every point: N^2 work that looks like
// a hang (1e9 on a 40k-point scan), and a surface blurred beyond its shape. The cloud's own
// size is a bound that needs no spacing estimate and no legitimate value comes near.
void check_feature_size(const PointCloud& cloud, double h, const std::string& file) {
  Vec3 lo = cloud.points.front(), hi = lo;
  for (const Vec3& q : cloud.points) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  const double diagonal = (hi - lo).norm();
  if (h > diagonal)
    throw ShapeError("feature_size " + num(h) + " is larger than the point cloud itself (diagonal " +
                     num(diagonal) + "): every point would be in every neighbourhood; give it in " + file +
                     "'s units, about 2.5 x the point spacing, or leave it out for that default");
}

}  // namespace

// point_set { "file" feature_size h sphere_radius f precision e normals file|estimate
//             projection mls|apss [weight gaussian|wendland] }
//  feature_size  h in the file's units; default 2.5 x the mean nearest-neighbour spacing
//  sphere_radius Br / h, in (0.5, 1], default 0.75: smaller balls leave gaps a ray slips
//                through; larger ones trust the polynomial farther than it is good
//  precision     epsilon / h, in (0, 0.1], default 1e-6
//  normals       file: the file's normals (an error if it has none); estimate: PCA normals
//                oriented outward; default: file when present, else estimate
//  projection    mls (Adamson & Alexa) or apss (Guennebaud & Gross), default mls
//  weight        gaussian (tapered to 0 at 3h, default) or wendland (compact, support 2.5h)
std::unique_ptr<Shape> make_point_set(const ShapeArgs& args) {
  const std::string file = args.string(0);
  const std::string path = args.resolve_path(file);

  PssParams p = read_params(args);
  const auto normals = args.keyword_word("normals");
  if (normals && *normals != "file" && *normals != "estimate")
    throw ShapeError("normals must be file or estimate, got " + *normals);

  const std::string key = surface_key(path, p, normals.value_or(""));
  {
    std::lock_guard<std::mutex> lock(made_mutex);
    auto it = made.find(key);
    if (it != made.end()) {
      if (auto shared = it->second.shape.lock()) {
        for (const auto& w : it->second.warnings) args.warn(w);
        return std::make_unique<SharedPointSet>(std::move(shared));
      }
      made.erase(it);
    }
  }
  std::vector<std::string> said;  // this statement's warnings, for later sharers
  auto warn = [&](const std::string& w) {
    said.push_back(w);
    args.warn(w);
  };

  std::vector<std::string> warnings;
  PointCloud cloud;
  try {
    cloud = load_point_cloud(path, warnings);
  } catch (const PointCloudError& e) {
    throw ShapeError(e.what());
  }
  for (const auto& w : warnings) warn(w);
  if (normals && *normals == "file" && !cloud.has_normals())
    throw ShapeError("normals file: " + file + " has no normals (use normals estimate)");
  if ((normals && *normals == "estimate") || !cloud.has_normals()) {
    if (!normals) warn(file + " has no normals: estimating them");
    try {
      estimate_normals(cloud);
    } catch (const PointCloudError& e) {
      throw ShapeError(e.what());
    }
  }

  p.open_surface = orient_normals(cloud, file, warn);
  if (p.h > 0) check_feature_size(cloud, p.h, file);

  auto shape = std::make_shared<const PointSetShape>(std::move(cloud), p);
  if (p.h > 0) {
    // A feature size far from the spacing is legal but rarely meant (e.g. a value in the
    // wrong units): say what the spacing is.
    const double spacing = shape->tree().mean_spacing(2000);
    if (p.h < 1.5 * spacing)
      warn("feature_size " + num(p.h) + " is below 1.5 x the point spacing " + num(spacing) +
                ": expect holes in the surface");
    else if (p.h > 10 * spacing)
      warn("feature_size " + num(p.h) + " is over 10 x the point spacing " + num(spacing) +
                ": the surface will be blurred and slow");
  }
  std::lock_guard<std::mutex> lock(made_mutex);
  made[key] = {shape, said};
  return std::make_unique<SharedPointSet>(std::move(shape));
}

}  // namespace pss
