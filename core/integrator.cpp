#include "core/integrator.h"

#include <algorithm>

namespace pss {

namespace {

// POV-Ray 3.7's tolerances (its MIN_ISECT_DEPTH and SHADOW_TOLERANCE): nearest hit kept at
// t >= 1e-4, shadow rays ignore t <= 1e-3.
constexpr double kMinHitDistance = 1e-4;
constexpr double kShadowTolerance = 1e-3;
// Continued rays (through surfaces that do not change the ior) use up no trace level, so
// POV-Ray bounds them by nothing; a stack of thousands of such surfaces would overflow ours.
// Past this many in a row the ray returns black, like a ray past max_trace_level.
constexpr int kMaxContinuedRays = 256;

double max_component(const RGB& c) { return c.maxCoeff(); }
double grey(const RGB& c) { return 0.297 * c[0] + 0.589 * c[1] + 0.114 * c[2]; }

}  // namespace

TraceResult Integrator::trace_camera_ray(const Ray& ray, RenderContext& ctx) const {
  ++ctx.stats.camera_rays;
  TraceResult result;
  InteriorStack stack;
  result.color = trace(ray, 1, 1.0, stack, ctx, &result);
  return result;
}

RGB Integrator::trace(const Ray& ray, int level, double weight, InteriorStack& stack,
                      RenderContext& ctx, TraceResult* first_hit) const {
  const GlobalSettings& g = scene_.globals;
  if (level > g.max_trace_level || weight < g.adc_bailout) return RGB::Zero();
  const Hit hit = bvh_.closest(ray, kMinHitDistance, kInfinity, ctx);
  if (!hit.found()) return scene_.background.rgb;
  if (first_hit) {
    first_hit->depth = hit.t;
    Vec3 n = hit.crossing.normal.normalized();
    if (n.dot(ray.dir) > 0) n = -n;
    first_hit->normal = n;
  }
  return shade(ray, hit, level, weight, stack, ctx);
}

RGB Integrator::shade(const Ray& ray, const Hit& hit, int level, double weight,
                      InteriorStack& stack, RenderContext& ctx) const {
  const GlobalSettings& g = scene_.globals;
  const Primitive& prim = *hit.crossing.prim;
  const Texture& tex = *prim.texture;
  const Finish& f = tex.finish;
  const Vec3 p = ray.at(hit.t);
  const Vec3 d = ray.dir.normalized();
  Vec3 n = hit.crossing.normal.normalized();
  if (n.dot(d) > 0) n = -n;  // shade two-sided: the normal faces the incoming ray

  PatternPoint at;
  at.p = p;
  at.normal = n;
  at.ray_dir = d;
  const Color pc = tex.pigment->eval(at, ctx);
  const bool legacy = g.language_version < 3.7;
  // Share of the surface's own colour; the rest of the light passes through.
  const double alpha = legacy ? 1.0 - (pc.filter * max_component(pc.rgb) + pc.transmit)
                              : 1.0 - pc.filter - pc.transmit;

  RGB color = pc.rgb * (f.ambient * g.ambient_light + f.emission) * alpha;

  // Direct light.
  const Vec3 reflected = d - 2.0 * d.dot(n) * n;
  for (const Light& light : scene_.lights) {
    Vec3 to_light = light.position - p;
    const double dist = to_light.norm();
    if (dist <= 0) continue;
    to_light /= dist;
    const double n_dot_l = n.dot(to_light);
    if (n_dot_l < 1e-10) continue;  // lit from behind: POV-Ray skips the light
    RGB lc = light.color * light.attenuation(dist);
    if (!light.shadowless) {
      ++ctx.stats.shadow_rays;
      lc *= light.is_area() ? area_light_visibility(hit.crossing, p, light, ctx)
                            : light_visibility(hit.crossing, p, light.position, ctx);
    }
    if ((lc == 0).all()) continue;  // negative lights darken, as in POV-Ray
    if (f.diffuse > 0) {
      const double intensity = f.brilliance != 1.0 ? std::pow(n_dot_l, f.brilliance) : n_dot_l;
      color += pc.rgb * lc * (f.diffuse * intensity * alpha);
    }
    // Highlights are not scaled by alpha (full strength on glass). Metallic tints them with
    // the pigment colour, less so at grazing light (POV-Ray's Fresnel-like factor).
    RGB highlight_tint = RGB::Ones();
    if (f.metallic > 0) {
      const double x = std::abs(std::acos(std::clamp(n_dot_l, -1.0, 1.0))) / (0.5 * kPi);
      const double fresnel = std::clamp(0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903, 0.0, 1.0);
      highlight_tint += f.metallic * (1.0 - fresnel) * (pc.rgb - RGB::Ones());
    }
    if (f.phong > 0) {
      const double c = reflected.dot(to_light);
      if (c > 0) color += lc * highlight_tint * (f.phong * std::pow(c, f.phong_size));
    }
    if (f.specular > 0) {
      const Vec3 h = (to_light - d).normalized();
      const double c = n.dot(h);
      if (c > 0) color += lc * highlight_tint * (f.specular * std::pow(c, 1.0 / f.roughness));
    }
  }

  // Reflection adds light without taking any away.
  const double refl_weight = weight * max_component(f.reflection);
  if (refl_weight >= g.adc_bailout && (f.reflection > 0).any()) {
    ++ctx.stats.reflected_rays;
    const Ray r{p, reflected, &hit.crossing};
    color += f.reflection * trace(r, level + 1, refl_weight, stack, ctx, nullptr);
  }

  // Transmission: the light passing through is multiplied by rgb*filter + transmit.
  const RGB pass = pc.transmitted();
  if (grey(pass) > g.adc_bailout)
    color += transmit(hit.crossing, p, d, n, pass, level, weight * max_component(pass), stack, ctx);
  return color;
}

// The ray continuing through a transparent surface: refracted when the ior changes, else
// straight on without using up a trace level (POV-Ray's "continued" ray).
RGB Integrator::transmit(const Crossing& from, const Vec3& p, const Vec3& d, const Vec3& n,
                         const RGB& pass, int level, double weight, InteriorStack& stack,
                         RenderContext& ctx) const {
  const Primitive& prim = *from.prim;
  const void* key = prim.interior ? static_cast<const void*>(prim.interior.get()) : static_cast<const void*>(&prim);
  const double ior_here = prim.interior ? prim.interior->ior : 1.0;
  const auto it = std::find_if(stack.begin(), stack.end(), [&](const Medium& m) { return m.key == key; });
  const double ior_from_now = stack.empty() ? 1.0 : stack.back().ior;
  InteriorStack child = stack;
  double ior_from, ior_to;
  if (it != stack.end()) {  // leaving this interior
    const bool innermost = it + 1 == stack.end();
    child.erase(child.begin() + (it - stack.begin()));
    // Leaving an interior that is not the innermost one (overlapping objects): POV-Ray
    // does not bend the ray.
    ior_from = innermost ? ior_here : 1.0;
    ior_to = innermost ? (child.empty() ? 1.0 : child.back().ior) : 1.0;
  } else {  // entering it
    ior_from = ior_from_now;
    ior_to = ior_here;
    child.push_back({key, ior_here});
  }
  const double eta = ior_from / ior_to;
  if (std::abs(eta - 1.0) < 1e-9) {
    if (ctx.continued_depth >= kMaxContinuedRays) return RGB::Zero();
    ++ctx.stats.refracted_rays;
    ++ctx.continued_depth;
    const RGB c = trace({p, d, &from}, level, weight, child, ctx, nullptr);  // continued: same level
    --ctx.continued_depth;
    return pass * c;
  }
  // Heckbert's refraction formula; n faces the incoming ray.
  const double c1 = -d.dot(n);
  const double k = 1.0 - eta * eta * (1.0 - c1 * c1);
  if (k < 0) {
    // Total internal reflection: a mirror ray, added unfiltered; the ray stays inside.
    ++ctx.stats.reflected_rays;
    const Vec3 r = d + 2.0 * c1 * n;
    return trace({p, r, &from}, level + 1, weight, stack, ctx, nullptr);
  }
  ++ctx.stats.refracted_rays;
  const Vec3 t = (eta * d + (eta * c1 - std::sqrt(k)) * n).normalized();
  return pass * trace({p, t, &from}, level + 1, weight, child, ctx, nullptr);
}

RGB Integrator::light_visibility(const Crossing& from, const Vec3& p, const Vec3& light_pos,
                                 RenderContext& ctx) const {
  const Vec3 delta = light_pos - p;
  const double length = delta.norm();
  const Ray ray{p, delta / length, &from};
  const double dist = length - kShadowTolerance;  // surfaces at the light itself do not shadow
  RGB filter = RGB::Ones();
  bool blocked = false;
  const size_t mark = ctx.lists.mark();
  CrossingList& list = ctx.lists.acquire();
  bvh_.for_each_candidate(ray, kShadowTolerance, dist, ctx, [&](const Object& o, bool blocks_all) {
    if (blocks_all) {
      blocked = o.occludes(ray, kShadowTolerance, dist, ctx);
      return !blocked;
    }
    // Transparent or no_shadow surfaces: walk every crossing, filtering the light at each.
    o.intersect(ray, kShadowTolerance, dist, list, ctx);
    for (const Crossing& c : list.crossings) {
      if (c.prim->no_shadow) continue;
      PatternPoint at;
      at.p = ray.at(c.t);
      at.ray_dir = ray.dir;
      filter *= c.prim->texture->pigment->eval(at, ctx).transmitted();
      if ((filter <= 0).all()) {
        blocked = true;
        return false;
      }
    }
    return true;
  });
  ctx.lists.release(ctx.lists.mark() - mark);
  return blocked ? RGB::Zero() : filter;
}

RGB Integrator::area_light_visibility(const Crossing& from, const Vec3& p, const Light& light,
                                      RenderContext& ctx) const {
  AreaSamples& s = ctx.scratch.get<AreaSamples>();
  s.from = &from;
  s.grid.assign(size_t(light.size1) * size_t(light.size2), RGB::Zero());
  s.done.assign(s.grid.size(), 0);
  return area_subset(p, light, 0, 0, light.size1 - 1, light.size2 - 1, s, ctx);
}

// POV-Ray's recursive 4-corner average over the light's sample grid: sub-rectangles share
// their edge samples, so the result is not a plain mean of the samples.
RGB Integrator::area_subset(const Vec3& p, const Light& light, int u1, int v1, int u2, int v2,
                            AreaSamples& s, RenderContext& ctx) const {
  auto sample = [&](int u, int v) -> const RGB& {
    const size_t i = size_t(v) * size_t(light.size1) + size_t(u);
    if (!s.done[i]) {
      s.grid[i] = light_visibility(*s.from, p, light.grid_point(u, v), ctx);
      s.done[i] = 1;
    }
    return s.grid[i];
  };
  if (u2 - u1 > 1 || v2 - v1 > 1) {
    const int um = (u1 + u2) / 2, vm = (v1 + v2) / 2;
    if (u2 - u1 > 1 && v2 - v1 > 1)
      return 0.25 * (area_subset(p, light, u1, v1, um, vm, s, ctx) +
                     area_subset(p, light, um, v1, u2, vm, s, ctx) +
                     area_subset(p, light, u1, vm, um, v2, s, ctx) +
                     area_subset(p, light, um, vm, u2, v2, s, ctx));
    if (u2 - u1 > 1)
      return 0.5 * (area_subset(p, light, u1, v1, um, v2, s, ctx) +
                    area_subset(p, light, um, v1, u2, v2, s, ctx));
    return 0.5 * (area_subset(p, light, u1, v1, u2, vm, s, ctx) +
                  area_subset(p, light, u1, vm, u2, v2, s, ctx));
  }
  return 0.25 * (sample(u1, v1) + sample(u2, v1) + sample(u1, v2) + sample(u2, v2));
}

}  // namespace pss
