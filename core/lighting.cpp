// Direct light for one texture layer, POV-Ray 3.7's model: ambient and emission, diffuse
// (brilliance, albedo, backside diffuse, crand), phong and specular highlights with their
// metallic tint; and the shadow rays, filtered by the transparent surfaces they cross.
#include <algorithm>

#include "core/integrator.h"
#include "core/reflectivity.h"
#include "core/texture/iridescence.h"

namespace pss {

namespace {

// Shadow rays ignore t <= 1e-3 (POV-Ray's SHADOW_TOLERANCE).
constexpr double kShadowTolerance = 1e-3;
// The nearest a projected_through object's surface may be to the point it lights (POV-Ray's
// intersection depth tolerance).
constexpr double kMinSurfaceDistance = 1e-4;
constexpr double kEpsilon = 1e-10;  // lights at N.L below this are behind the surface

// The diffuse, phong and specular amounts with POV-Ray's `albedo` normalisation: the value
// given is what the surface reflects in total, so the lobe's peak is scaled up.
double diffuse_scale(const Finish& f) { return f.diffuse_albedo ? (f.brilliance + 1.0) / 2.0 : 1.0; }
double phong_scale(const Finish& f) { return f.phong_albedo ? (f.phong_size + 1.0) / 2.0 : 1.0; }
// Where the shadow ray entered the primitive it leaves at crossing i (0: it started inside).
double entered_at(const CrossingList& list, size_t i) {
  const Primitive* prim = list.crossings[i].prim;
  while (i-- > 0)
    if (list.crossings[i].prim == prim && list.crossings[i].entering) return list.crossings[i].t;
  return 0.0;
}

double specular_scale(const Finish& f) {
  if (!f.specular_albedo) return 1.0;
  return (1.0 / f.roughness + 2.0) / (4.0 * (2.0 - std::pow(2.0, -0.5 / f.roughness)));
}

// Phong and specular from one light. Highlights are not scaled by alpha (full strength on glass).
// Metallic tints them with the pigment colour, less so at grazing light (POV-Ray's Fresnel-like
// factor).
void add_highlights(const Finish& f, const RGB& pigment, const RGB& lc, double n_dot_l, const Vec3& to_light,
                    const Vec3& reflected, const Vec3& n, const Vec3& d, RGB& color) {
  RGB highlight_tint = RGB::Ones();
  if (f.metallic > 0)
    highlight_tint += f.metallic * (1.0 - metallic_fresnel(n_dot_l)) * (pigment - RGB::Ones());
  if (f.phong > 0) {
    const double c = reflected.dot(to_light);
    if (c > 0) color += lc * highlight_tint * (f.phong * phong_scale(f) * std::pow(c, f.phong_size));
  }
  if (f.specular > 0) {
    const Vec3 h = (to_light - d).normalized();
    const double c = n.dot(h);
    if (c > 0) color += lc * highlight_tint * (f.specular * specular_scale(f) * std::pow(c, 1.0 / f.roughness));
  }
}

}  // namespace

RGB Integrator::direct_light(const Finish& f, const Color& pc, double alpha, const Vec3& n,
                             const SurfacePoint& s, RenderContext& ctx) const {
  const GlobalSettings& g = scene_.globals;
  RGB color = pc.rgb * (f.ambient * g.ambient_light + f.emission) * alpha;
  const Vec3 reflected = s.d - 2.0 * s.d.dot(n) * n;
  // A light_group's objects: its lights, and the scene's only under global_lights on.
  const LightGroup* group = s.crossing->prim->light_group;
  const size_t global_count = scene_.lights.size();
  if (!group || group->global_lights)
    for (size_t li = 0; li < global_count; ++li)
      add_light(scene_.lights[li], int(li), f, pc, alpha, n, reflected, s, ctx, color);
  if (group)
    for (size_t gi = 0; gi < group->lights.size(); ++gi)
      add_light(group->lights[gi], int(global_count + gi), f, pc, alpha, n, reflected, s, ctx, color);
  return color;
}

void Integrator::add_light(const Light& light, int index, const Finish& f, const Color& pc, double alpha,
                           const Vec3& n, const Vec3& reflected, const SurfacePoint& s, RenderContext& ctx,
                           RGB& color) const {
  const Vec3& d = s.d;
  Vec3 to_light = light.position - s.p;
  double dist = to_light.norm();
  if (dist <= 0) return;
  to_light /= dist;
  Vec3 shadow_target = light.position;
  bool shadowed = !light.shadowless;
  if (light.parallel) {
    // From the nearest point of the plane through the light, across the light's axis;
    // a point behind that plane is lit but takes no shadow.
    const double depth = (s.p - light.position).dot(light.axis);
    to_light = -light.axis;
    shadow_target = s.p - depth * light.axis;
    shadowed = shadowed && depth > 0;
    dist = std::abs(depth);  // fading too is by the distance from the plane (measured)
  }
  const double n_dot_l = n.dot(to_light);
  // A light behind the surface lights it only through a backside diffuse value, or with its
  // diffuse under double_illuminate (no highlights either way: measured on POV-Ray 3.7).
  const bool back = n_dot_l < kEpsilon;
  const double back_diffuse = s.crossing->prim->visibility.double_illuminate ? f.diffuse : f.diffuse_back;
  if (back && back_diffuse == 0) return;
  // Nothing of this light shows without diffuse or a highlight, so it needs no shadow ray
  // (POV-Ray shoots none: a diffuse 0 sky sphere's shadow ray count is 0).
  const double diffuse = (back ? back_diffuse : f.diffuse) * diffuse_scale(f);
  if (!(diffuse > 0) && (back || !(f.phong > 0 || f.specular > 0))) return;
  RGB lc = light.color * light.attenuation(dist);
  if (light.kind != Light::Kind::Point) {
    const double beam = light.beam(s.p);
    if (beam <= 0) return;  // outside the cone: no shadow ray either (POV-Ray)
    lc *= beam;
  }
  if (shadowed || light.projected_through) {  // shadowless: only the projected_through test
    ++ctx.stats.shadow_rays;
    lc *= light.is_area() && !light.parallel ? area_light_visibility(*s.crossing, s.p, light, index, ctx)
                                             : light_visibility(*s.crossing, s.p, shadow_target, light, ctx);
  }
  if (light.media_attenuation && !scene_.fogs.empty())
    lc *= fog_transmittance(scene_.fogs, {s.p, to_light}, light.parallel ? dist : (shadow_target - s.p).norm());
  if ((lc == 0).all()) return;  // negative lights darken, as in POV-Ray
  if (f.irid > 0) lc *= iridescence(f, scene_.globals.irid_wavelength, n_dot_l, d.dot(n), s.p);
  if (diffuse > 0) {
    const double c = std::abs(n_dot_l);
    const double intensity = f.brilliance != 1.0 ? std::pow(c, f.brilliance) : c;
    double amount = diffuse * intensity * alpha;
    if (f.crand > 0) amount -= crand_noise(s.p, index) * f.crand;
    color += pc.rgb * lc * amount;
  }
  if (!back) add_highlights(f, pc.rgb, lc, n_dot_l, to_light, reflected, n, d, color);
}

RGB Integrator::light_visibility(const Crossing& from, const Vec3& p, const Vec3& light_pos, const Light& light,
                                 RenderContext& ctx) const {
  const Vec3 delta = light_pos - p;
  const double length = delta.norm();
  const Ray ray{p, delta / length, &from};
  double dist = length - kShadowTolerance;  // surfaces at the light itself do not shadow
  if (light.projected_through) {
    Crossing through;
    if (!light.projected_through->nearest(ray, kMinSurfaceDistance, length, RaySight::All, through, ctx))
      return RGB::Zero();  // the way misses the object (or meets it past the light)
    if (light.shadowless) return RGB::Ones();
    dist = std::min(dist, through.t - kShadowTolerance);  // POV-Ray: only what lies before it shadows
  }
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
    for (size_t i = 0; i < list.crossings.size(); ++i) {
      const Crossing& c = list.crossings[i];
      if (!c.surface || c.prim->no_shadow) continue;
      PatternPoint at;
      at.p = ray.at(c.t);
      at.ray_dir = ray.dir;
      at.has_uv = c.prim->uv_at(at.p, c.surface_id, at.u, at.v);
      filter *= shadow_filter(c.prim->texture_at(c.surface_id, c.normal.dot(ray.dir) > 0), at, ctx);
      if (!c.entering && c.prim->interior) filter *= interior_fade(*c.prim->interior, c.t - entered_at(list, i));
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

RGB Integrator::area_light_visibility(const Crossing& from, const Vec3& p, const Light& light, int light_index,
                                      RenderContext& ctx) const {
  AreaSamples& s = ctx.scratch.get<AreaSamples>();
  s.from = &from;
  s.axes = light.area_axes(p);
  s.jitter_seed = light.jitter ? Light::jitter_seed(p, light_index) : 0;
  s.grid.assign(size_t(light.size1) * size_t(light.size2), RGB::Zero());
  s.done.assign(s.grid.size(), 0);
  return area_subset(p, light, 0, 0, light.size1 - 1, light.size2 - 1, 0, s, ctx);
}

namespace {

// adaptive's test of a part's four corner samples (measured on POV-Ray 3.7: one corner of
// four apart by 0.0332 in each channel, or by 0.09 in one, is taken as agreeing; 0.0335 in
// each or 0.11 in one is not).
constexpr double kAdaptiveAgree = 0.1;
bool corners_agree(const RGB& a, const RGB& b, const RGB& c, const RGB& d) {
  const RGB* k[] = {&a, &b, &c, &d};
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if ((*k[i] - *k[j]).abs().sum() > kAdaptiveAgree) return false;
  return true;
}

}  // namespace

// POV-Ray's recursive 4-corner average over the light's sample grid: a rectangle wider than
// one step either way is split at floor/ceil of its middle into 4 (so an even grid's halves
// share no edge, an odd one's do; a one-step span gives two equal halves), each averaged the
// same way (measured with a pinhole under the light: each sample's weight, 2x2 to 9x9).
// Under adaptive N a part at depth N or more whose corners agree is not split.
RGB Integrator::area_subset(const Vec3& p, const Light& light, int u1, int v1, int u2, int v2, int depth,
                            AreaSamples& s, RenderContext& ctx) const {
  auto sample = [&](int u, int v) -> const RGB& {
    const size_t i = size_t(v) * size_t(light.size1) + size_t(u);
    if (!s.done[i]) {
      const Vec3 at = light.jitter ? light.grid_point(u, v, s.axes, light.sample_jitter(s.jitter_seed, u, v, 0),
                                                      light.sample_jitter(s.jitter_seed, u, v, 1))
                                   : light.grid_point(u, v, s.axes);
      s.grid[i] = light_visibility(*s.from, p, at, light, ctx);
      s.done[i] = 1;
    }
    return s.grid[i];
  };
  const bool splits = u2 - u1 > 1 || v2 - v1 > 1;
  if (splits && depth >= light.adaptive) {
    const RGB &a = sample(u1, v1), &b = sample(u2, v1), &c = sample(u1, v2), &d = sample(u2, v2);
    if (corners_agree(a, b, c, d)) return 0.25 * (a + b + c + d);
  }
  if (splits) {
    const int ul = (u1 + u2) / 2, uh = (u1 + u2 + 1) / 2, vl = (v1 + v2) / 2, vh = (v1 + v2 + 1) / 2;
    const int next = depth + 1;
    return 0.25 * (area_subset(p, light, u1, v1, ul, vl, next, s, ctx) +
                   area_subset(p, light, uh, v1, u2, vl, next, s, ctx) +
                   area_subset(p, light, u1, vh, ul, v2, next, s, ctx) +
                   area_subset(p, light, uh, vh, u2, v2, next, s, ctx));
  }
  return 0.25 * (sample(u1, v1) + sample(u2, v1) + sample(u1, v2) + sample(u2, v2));
}

}  // namespace pss
