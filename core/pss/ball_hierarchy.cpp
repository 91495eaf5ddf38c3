#include "core/pss/ball_hierarchy.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <stdexcept>

#include "core/parallel.h"

namespace pss {

namespace {

// Per-query data rides behind the intersect context (Embree passes the context to filters).
struct CollectContext {
  RTCIntersectContext base;
  std::vector<uint32_t>* out;
};

// Records every candidate and rejects it, so Embree keeps traversing: all hits, any order,
// entry and exit of a ball both reported (deduplicated by the caller).
void collect_filter(const RTCFilterFunctionNArguments* args) {
  auto* ctx = reinterpret_cast<CollectContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    ctx->out->push_back(RTCHitN_primID(args->hit, args->N, i));
    args->valid[i] = 0;
  }
}

}  // namespace

BallHierarchy::BallHierarchy(const std::vector<Vec3>& centres, double radius) : radius_(radius) {
  AABB box;
  for (const Vec3& c : centres) box.extend(c);
  if (!centres.empty()) offset_ = box.center();
  RTCDevice device = rtcNewDevice(kEmbreeDeviceConfig);
  if (!device) throw std::runtime_error("point_set: cannot create the Embree device");
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                        RTC_FORMAT_FLOAT4, 4 * sizeof(float),
                                                        std::max<size_t>(centres.size(), 1)));
  // Inflate against float rounding of centres and rays: a ball is never missed; the exact
  // segment is recomputed in double by the caller.
  const double scale = (box.empty() ? 0.0 : (box.hi - box.lo).cwiseAbs().maxCoeff()) + radius;
  const float r = static_cast<float>(radius * (1 + 1e-4) + 1e-6 * scale);
  for (size_t i = 0; i < centres.size(); ++i) {
    const Vec3 c = centres[i] - offset_;
    v[4 * i + 0] = static_cast<float>(c.x());
    v[4 * i + 1] = static_cast<float>(c.y());
    v[4 * i + 2] = static_cast<float>(c.z());
    v[4 * i + 3] = r;
  }
  if (centres.empty()) {
    // A ball no ray can reach keeps the scene valid.
    v[0] = v[1] = v[2] = 1e30f;
    v[3] = 0;
  }
  rtcSetGeometryIntersectFilterFunction(geom, collect_filter);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene);
  device_ = device;
  scene_ = scene;
}

BallHierarchy::~BallHierarchy() {
  if (scene_) rtcReleaseScene(static_cast<RTCScene>(scene_));
  if (device_) rtcReleaseDevice(static_cast<RTCDevice>(device_));
}

void BallHierarchy::collect(const Ray& ray, double t0, double t1, std::vector<uint32_t>& out) const {
  out.clear();
  const double len = ray.dir.norm();
  if (!(len > 0) || !(t1 >= t0)) return;
  const Vec3 dir = ray.dir / len;
  // Start one ball diameter early and end one late: a ball containing part of the segment
  // then has its boundary crossing inside the query, so even a segment lying wholly inside
  // one ball reports it.
  const double margin = 2 * radius_ * (1 + 1e-3);
  const Vec3 o = ray.at(t0) - offset_ - margin * dir;
  const double far = (t1 - t0) * len + 2 * margin;

  CollectContext ctx;
  rtcInitIntersectContext(&ctx.base);
  ctx.out = &out;
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(o.x());
  rh.ray.org_y = static_cast<float>(o.y());
  rh.ray.org_z = static_cast<float>(o.z());
  rh.ray.dir_x = static_cast<float>(dir.x());
  rh.ray.dir_y = static_cast<float>(dir.y());
  rh.ray.dir_z = static_cast<float>(dir.z());
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = static_cast<float>(far);
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(static_cast<RTCScene>(scene_), &ctx.base, &rh);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace pss
