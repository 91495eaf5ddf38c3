// Whitted-style recursive ray tracing with POV-Ray 3.7's finish model: ambient, diffuse,
// phong and specular highlights, shadows filtered by transparent occluders, reflection,
// refraction with an interior stack and total internal reflection, trace level and ADC.
#pragma once

#include <vector>

#include "core/scene.h"
#include "core/scene_bvh.h"

namespace pss {

// What one camera ray brings back: colour, plus the first hit for the AOVs.
struct TraceResult {
  RGB color = RGB::Zero();
  double depth = kInfinity;
  Vec3 normal = Vec3::Zero();
};

class Integrator {
 public:
  Integrator(const Scene& scene, const SceneBvh& bvh) : scene_(scene), bvh_(bvh) {}

  TraceResult trace_camera_ray(const Ray& ray, RenderContext& ctx) const;

 private:
  // The interiors a ray is inside, innermost last (POV-Ray's interior list). An object
  // without an interior statement is its own medium of ior 1.
  struct Medium {
    const void* key;
    double ior;
  };
  using InteriorStack = std::vector<Medium>;

  RGB trace(const Ray& ray, int level, double weight, InteriorStack& stack, RenderContext& ctx,
            TraceResult* first_hit) const;
  RGB shade(const Ray& ray, const Hit& hit, int level, double weight, InteriorStack& stack,
            RenderContext& ctx) const;
  // Light arriving through the surface, already scaled by `pass` (rgb*filter + transmit)
  // except after total internal reflection, whose mirror ray POV-Ray adds unfiltered.
  // Every ray leaving the surface (here and below) carries the crossing `from` it leaves.
  RGB transmit(const Crossing& from, const Vec3& p, const Vec3& d, const Vec3& n, const RGB& pass,
               int level, double weight, InteriorStack& stack, RenderContext& ctx) const;
  // Light reaching `p` (on `from`) from the light sample at `light_pos`, filtered by what
  // lies between.
  RGB light_visibility(const Crossing& from, const Vec3& p, const Vec3& light_pos,
                       RenderContext& ctx) const;
  // An area light's samples (each computed once) for one shading point: thread scratch.
  struct AreaSamples {
    const Crossing* from = nullptr;
    std::vector<RGB> grid;
    std::vector<char> done;
  };
  RGB area_light_visibility(const Crossing& from, const Vec3& p, const Light& light,
                            RenderContext& ctx) const;
  RGB area_subset(const Vec3& p, const Light& light, int u1, int v1, int u2, int v2, AreaSamples& s,
                  RenderContext& ctx) const;

  const Scene& scene_;
  const SceneBvh& bvh_;
};

}  // namespace pss
