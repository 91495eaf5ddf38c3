// Whitted-style recursive ray tracing with POV-Ray 3.7's texture and finish model: textures
// chosen or blended by patterns (each entry shaded in full, then blended), layered textures
// (each layer over the ones below, filtered by the layers above it), perturbed normals,
// ambient, diffuse (with backside diffuse and crand), phong and specular highlights,
// iridescence, shadows filtered by transparent occluders, variable (fresnel) reflection,
// refraction with an interior stack, total internal reflection and interior fading, trace
// level and ADC.
//
// integrator.cpp: rays, textures and layers; lighting.cpp: direct light, highlights and
// shadows; reflectivity.cpp: variable reflection, metallic reflection, interior fading.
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

// Where a ray meets a surface: what every layer of the texture there shares.
struct SurfacePoint {
  const Crossing* crossing = nullptr;
  Vec3 p = Vec3::Zero();           // the hit point
  Vec3 d = Vec3::Zero();           // unit direction of the incoming ray
  Vec3 raw_normal = Vec3::Zero();  // the geometric normal, turned to face the incoming ray
  PatternPoint at;                 // where patterns are evaluated
  double ior_ratio = 1.0;          // ior beyond the surface / ior before it (fresnel)
  RGB fade = RGB::Ones();          // interior fading of the light coming through
};

class Integrator {
 public:
  Integrator(const Scene& scene, const SceneBvh& bvh)
      : scene_(scene), bvh_(bvh), atmosphere_(!scene.fogs.empty() || !scene.rainbows.empty()) {}

  // max_distance: the farthest the camera ray itself may hit (mesh_camera's limit).
  TraceResult trace_camera_ray(const Ray& ray, RenderContext& ctx, double max_distance = kInfinity) const;

 private:
  // The interiors a ray is inside, innermost last (POV-Ray's interior list). An object
  // without an interior statement is its own medium of ior 1.
  struct Medium {
    const void* key;
    double ior;
    bool hollow;  // fog reaches a ray only outside every non-hollow object (POV-Ray)
  };
  using InteriorStack = std::vector<Medium>;
  // The iors on both sides of a surface for a ray crossing it, and the stack beyond it.
  struct Interface {
    double ior_from = 1, ior_to = 1;
    bool leaving = false;
    size_t medium = 0;  // leaving: the index of the medium left in the stack
  };
  struct Depth {       // recursion state shared by every ray of a path
    int level;
    double weight;
  };

  RGB trace(const Ray& ray, int level, double weight, InteriorStack& stack, RenderContext& ctx,
            TraceResult* first_hit, double max_distance = kInfinity) const;
  // What a ray that meets nothing sees: the sky sphere over the background, or the background.
  RGB sky(const Ray& ray, RenderContext& ctx) const;
  // The rainbows and fogs between the ray's start and `length` along it, over `color`.
  RGB fogged(const Ray& ray, double length, const InteriorStack& stack, const RGB& color) const;
  RGB shade(const Ray& ray, const Hit& hit, const Depth& depth, InteriorStack& stack,
            RenderContext& ctx) const;
  // A texture's full shading at the point: maps and lists shade each entry and blend.
  RGB shade_texture(const Texture& tex, const SurfacePoint& s, const Depth& depth,
                    InteriorStack& stack, RenderContext& ctx) const;
  // A plain or layered texture: the layers from the top down, each filtered by those above.
  RGB shade_layers(const Texture& tex, const SurfacePoint& s, const Depth& depth,
                   InteriorStack& stack, RenderContext& ctx) const;
  // keep_reflections false: the layers' reflections are left out where the transmitted ray
  // reflects totally; `redo` is set when one was left out but nothing is transmitted.
  RGB shade_layers(const Texture& tex, const SurfacePoint& s, const Depth& depth, InteriorStack& stack,
                   RenderContext& ctx, bool keep_reflections, bool& redo) const;
  // One layer's ambient, diffuse and highlights (lighting.cpp).
  RGB direct_light(const Finish& f, const Color& pc, double alpha, const Vec3& n,
                   const SurfacePoint& s, RenderContext& ctx) const;
  // Adds one light's diffuse and highlights there to `color` (index: the light's number, for crand).
  void add_light(const Light& light, int index, const Finish& f, const Color& pc, double alpha, const Vec3& n,
                 const Vec3& reflected, const SurfacePoint& s, RenderContext& ctx, RGB& color) const;
  // The mirror ray for a layer's normal n (corrected, as POV-Ray does, when the perturbed
  // normal would send it into the surface), its colour raised to the finish's exponent.
  RGB reflect(const SurfacePoint& s, const Vec3& n, double exponent, const Depth& depth,
              InteriorStack& stack, RenderContext& ctx) const;
  Interface interface_at(const Primitive& prim, const InteriorStack& stack) const;
  // How the transmitted ray leaves the surface at s for the top layer's normal n (facing the
  // incoming ray): straight on (continued), refracted, or totally reflected.
  struct Bend {
    Interface f;
    double eta = 1, c1 = 0, k = 1;  // ior_from / ior_to, cos of incidence, Heckbert's k
    bool continued = false;         // no change of ior
    bool total() const { return !continued && k < 0; }
  };
  Bend bend_at(const SurfacePoint& s, const Vec3& n, const InteriorStack& stack) const;
  // Light arriving through the surface, already scaled by `pass` (rgb*filter + transmit)
  // except after total internal reflection, whose mirror ray POV-Ray adds unfiltered.
  // Every ray leaving the surface (here and below) carries the crossing `from` it leaves.
  RGB transmit(const SurfacePoint& s, const Vec3& n, const RGB& pass, const Depth& depth,
               InteriorStack& stack, RenderContext& ctx) const;
  // Light reaching `p` (on `from`) from the sample at `light_pos` of `light`, filtered by
  // what lies between (none for a shadowless light), and nothing unless the way crosses the
  // light's projected_through object.
  RGB light_visibility(const Crossing& from, const Vec3& p, const Vec3& light_pos, const Light& light,
                       RenderContext& ctx) const;
  // An area light's samples (each computed once) for one shading point: thread scratch.
  struct AreaSamples {
    const Crossing* from = nullptr;
    Light::AreaAxes axes;  // the light's axes as the lit point sees them
    uint64_t jitter_seed = 0;  // under jitter: Light::jitter_seed of the point and the light
    std::vector<RGB> grid;
    std::vector<char> done;
  };
  RGB area_light_visibility(const Crossing& from, const Vec3& p, const Light& light, int light_index,
                            RenderContext& ctx) const;
  RGB area_subset(const Vec3& p, const Light& light, int u1, int v1, int u2, int v2, int depth,
                  AreaSamples& s, RenderContext& ctx) const;

  const Scene& scene_;
  const SceneBvh& bvh_;
  const bool atmosphere_;  // fog or rainbows: applied to every ray
};

// The light a texture lets through at a point for a shadow ray (rgb*filter + transmit,
// multiplied over layers, blended over maps).
RGB shadow_filter(const Texture& tex, const PatternPoint& at, ThreadContext& ctx);
// A plain texture chosen at the point for a layer (lists pick their entry, maps the entry
// with the larger weight: POV-Ray allows no patterned texture as a layer).
const Texture& resolve_layer(const Texture& tex, const PatternPoint& at, ThreadContext& ctx);

}  // namespace pss
