#include "core/integrator.h"

#include <algorithm>

#include "core/reflectivity.h"

namespace pss {

namespace {

// POV-Ray 3.7's tolerances (its MIN_ISECT_DEPTH): nearest hit kept at t >= 1e-4.
constexpr double kMinHitDistance = 1e-4;
// Continued rays (through surfaces that do not change the ior) use up no trace level, so
// POV-Ray bounds them by nothing; a stack of thousands of such surfaces would overflow ours.
// Past this many in a row the ray returns black, like a ray past max_trace_level.
constexpr int kMaxContinuedRays = 256;

double grey(const RGB& c) { return 0.297 * c[0] + 0.589 * c[1] + 0.114 * c[2]; }

// An average texture's weighted mean of what `of` gives for each of its textures.
template <class Of>
RGB average_of(const Texture& tex, Of of) {
  RGB sum = RGB::Zero();
  double total = 0;
  for (const auto& e : tex.textures.entries) {
    sum += e.value * of(*e.item);
    total += e.value;
  }
  return total != 0 ? RGB(sum / total) : RGB::Zero();
}

const void* medium_key(const Primitive& prim) {
  return prim.interior ? static_cast<const void*>(prim.interior.get()) : static_cast<const void*>(&prim);
}

}  // namespace

TraceResult Integrator::trace_camera_ray(const Ray& ray, RenderContext& ctx, double max_distance) const {
  ++ctx.stats.camera_rays;
  TraceResult result;
  // The thread's interior stack, reused from ray to ray (rays push and pop in place).
  InteriorStack& stack = ctx.scratch.get<InteriorStack>();
  stack.clear();
  result.color = trace(ray, 1, 1.0, stack, ctx, &result, max_distance);
  return result;
}

RGB Integrator::trace(const Ray& ray, int level, double weight, InteriorStack& stack,
                      RenderContext& ctx, TraceResult* first_hit, double max_distance) const {
  const GlobalSettings& g = scene_.globals;
  if (level > g.max_trace_level || weight < g.adc_bailout) return RGB::Zero();
  const RaySight sight = ctx.after_reflection ? RaySight::Reflection : RaySight::Camera;
  const Hit hit = bvh_.closest(ray, kMinHitDistance, max_distance, ctx, sight);
  if (!hit.found()) {
    const RGB c = scene_.sky ? sky(ray, ctx) : scene_.background.rgb;
    return atmosphere_ ? fogged(ray, kFogMissDistance, stack, c) : c;
  }
  if (first_hit) {
    first_hit->depth = hit.t;
    Vec3 n = hit.crossing.normal.normalized();
    if (n.dot(ray.dir) > 0) n = -n;
    first_hit->normal = n;
  }
  const RGB c = shade(ray, hit, {level, weight}, stack, ctx);
  return atmosphere_ ? fogged(ray, hit.t, stack, c) : c;
}

RGB Integrator::sky(const Ray& ray, RenderContext& ctx) const {
  return scene_.sky->color(ray.dir.normalized(), scene_.background.rgb, ctx);
}

RGB Integrator::fogged(const Ray& ray, double length, const InteriorStack& stack, const RGB& color) const {
  for (const Medium& m : stack)
    if (!m.hollow) return color;
  // POV-Ray: rainbows first, then the fogs over them.
  const RGB c = scene_.rainbows.empty() ? color : apply_rainbows(scene_.rainbows, ray, length, color);
  return scene_.fogs.empty() ? c : apply_fogs(scene_.fogs, ray, length, c);
}

Integrator::Interface Integrator::interface_at(const Primitive& prim, const InteriorStack& stack) const {
  const void* key = medium_key(prim);
  const double ior_here = prim.interior ? prim.interior->ior : 1.0;
  const auto it = std::find_if(stack.begin(), stack.end(), [&](const Medium& m) { return m.key == key; });
  Interface f;
  if (it != stack.end()) {  // leaving this interior
    f.leaving = true;
    f.medium = size_t(it - stack.begin());
    // Leaving an interior that is not the innermost one (overlapping objects): POV-Ray
    // does not bend the ray.
    const bool innermost = it + 1 == stack.end();
    f.ior_from = innermost ? ior_here : 1.0;
    f.ior_to = !innermost ? 1.0 : stack.size() > 1 ? stack[stack.size() - 2].ior : 1.0;
  } else {  // entering it
    f.ior_from = stack.empty() ? 1.0 : stack.back().ior;
    f.ior_to = ior_here;
  }
  return f;
}

RGB Integrator::shade(const Ray& ray, const Hit& hit, const Depth& depth, InteriorStack& stack,
                      RenderContext& ctx) const {
  const Primitive& prim = *hit.crossing.prim;
  SurfacePoint s;
  s.crossing = &hit.crossing;
  s.p = ray.at(hit.t);
  s.d = ray.dir.normalized();
  s.raw_normal = hit.crossing.normal.normalized();
  const bool from_inside = s.raw_normal.dot(s.d) > 0;
  if (from_inside) s.raw_normal = -s.raw_normal;  // shade two-sided
  s.at.p = s.p;
  s.at.normal = s.raw_normal;
  s.at.ray_dir = s.d;
  s.at.has_uv = prim.uv_at(s.p, hit.crossing.surface_id, s.at.u, s.at.v);
  const Interface f = interface_at(prim, stack);
  s.ior_ratio = f.ior_to / f.ior_from;
  // A ray leaving an interior that fades: the light coming through the surface is dimmed
  // by the distance travelled inside (POV-Ray: only where the ray leaves the same object,
  // and only the transmitted light, not the surface's own colour; measured).
  s.fade = f.leaving && prim.interior ? interior_fade(*prim.interior, hit.t * ray.dir.norm()) : RGB::Ones();
  return shade_texture(prim.texture_at(hit.crossing.surface_id, from_inside), s, depth, stack, ctx);
}

RGB Integrator::shade_texture(const Texture& tex, const SurfacePoint& s, const Depth& depth,
                              InteriorStack& stack, RenderContext& ctx) const {
  switch (tex.kind) {
    case Texture::Kind::Plain:
    case Texture::Kind::Layered:
      return shade_layers(tex, s, depth, stack, ctx);
    case Texture::Kind::List:
      return shade_texture(*tex.list[size_t(tex.pattern.index(s.at, ctx))], s, depth, stack, ctx);
    case Texture::Kind::Map: {
      const std::shared_ptr<const Texture> *lo, *hi;
      double w;
      tex.textures.lookup(tex.pattern.value(s.at, ctx), lo, hi, w);
      const RGB a = shade_texture(**lo, s, depth, stack, ctx);
      if (w <= 0) return a;
      return (1 - w) * a + w * shade_texture(**hi, s, depth, stack, ctx);
    }
    case Texture::Kind::Average:  // POV-Ray lights each texture and weights the results
      return average_of(tex, [&](const Texture& t) { return shade_texture(t, s, depth, stack, ctx); });
  }
  return RGB::Zero();
}

// POV-Ray traces no reflection of a surface where the light it transmits reflects totally:
// that mirror ray is its reflection (measured: a glass prism's totally reflecting face shows
// the same light with reflection 0.3 or fresnel reflection as without, transparent or half
// so). Tracing both doubled the light there and the rays at every such bounce. The layers are
// shaded leaving those reflections out; if nothing is transmitted after all, again with them.
RGB Integrator::shade_layers(const Texture& tex, const SurfacePoint& s, const Depth& depth,
                             InteriorStack& stack, RenderContext& ctx) const {
  bool redo = false;
  const RGB c = shade_layers(tex, s, depth, stack, ctx, false, redo);
  return redo ? shade_layers(tex, s, depth, stack, ctx, true, redo) : c;
}

RGB Integrator::shade_layers(const Texture& tex, const SurfacePoint& s, const Depth& depth,
                             InteriorStack& stack, RenderContext& ctx, bool keep_reflections,
                             bool& redo) const {
  const GlobalSettings& g = scene_.globals;
  const bool legacy = g.language_version < 3.7;
  const size_t layers = tex.kind == Texture::Kind::Layered ? tex.list.size() : 1;
  RGB color = RGB::Zero();
  RGB filter = RGB::Ones();          // what the layers above let through
  RGB last_reflectivity = RGB::Zero();
  bool reflected = false;
  bool total = false;                // the transmitted ray would reflect totally
  bool left_out = false;             // a reflection was left out for it
  Vec3 top_normal = s.raw_normal;
  for (size_t i = 0; i < layers && grey(filter) > g.adc_bailout; ++i) {
    const Texture& layer = layers == 1 ? tex : resolve_layer(*tex.list[layers - 1 - i], s.at, ctx);
    const Finish& f = layer.finish;
    // A perturbed normal that turns away from the viewer stays turned away, as POV-Ray's does
    // (measured: a bump across a pattern's step can flip it; lit from behind, it shades dark).
    Vec3 n = layer.normal ? layer.normal->perturb(s.raw_normal, s.at, ctx) : s.raw_normal;
    if (i == 0) {
      top_normal = n;
      total = !keep_reflections && bend_at(s, n, stack).total();
    }
    const Color pc = layer.pigment->eval(s.at, ctx);
    // Share of the surface's own colour; the rest of the light passes through.
    const double alpha = legacy ? 1.0 - (pc.filter * pc.rgb.maxCoeff() + pc.transmit) : 1.0 - pc.filter - pc.transmit;
    color += filter * direct_light(f, pc, alpha, n, s, ctx);
    // Reflection adds light without taking any away, and a lower layer's reflection is not
    // filtered by the layers above it (POV-Ray, measured), unlike its own colour.
    if (has_reflection(f)) {
      const RGB r = reflectivity(f, -s.d.dot(n), s.ior_ratio, pc.rgb);
      const Depth child{depth.level + 1, depth.weight * reflection_weight(f, r)};
      if (child.weight >= g.adc_bailout && (r != 0).any()) {
        if (total) left_out = true;
        else color += r * reflect(s, n, f.reflection_exponent, child, stack, ctx);
      }
      last_reflectivity = r;
      reflected = true;
    }
    filter *= pc.transmitted();
    // conserve_energy: what the (last) reflection takes is not transmitted.
    if (f.conserve_energy && reflected) filter *= (RGB::Ones() - last_reflectivity).cwiseMin(1.0);
  }
  // Transmission: the light passing through is multiplied by the layers' rgb*filter + transmit.
  const bool transmits = grey(filter) > g.adc_bailout;
  if (left_out && !transmits) {
    redo = true;
    return RGB::Zero();
  }
  if (transmits)
    color += s.fade * transmit(s, top_normal, filter, {depth.level, depth.weight * filter.maxCoeff()}, stack, ctx);
  return color;
}

RGB Integrator::reflect(const SurfacePoint& s, const Vec3& n, double exponent, const Depth& depth,
                        InteriorStack& stack, RenderContext& ctx) const {
  const Vec3& raw = s.raw_normal;
  Vec3 r = s.d - 2.0 * s.d.dot(n) * n;
  // A perturbed normal may send the mirror ray into the surface: POV-Ray then reflects
  // about the geometric normal, or reflects the ray back out about it.
  const double into = r.dot(raw);
  if (into < 0) {
    if (r.dot(n) < 0) r = s.d - 2.0 * s.d.dot(raw) * raw;
    else r -= 2.0 * into * raw;
    r.normalize();
  }
  ++ctx.stats.reflected_rays;
  const bool was_reflected = ctx.after_reflection;
  ctx.after_reflection = true;
  const RGB c = trace({s.p, r, s.crossing}, depth.level, depth.weight, stack, ctx, nullptr);
  ctx.after_reflection = was_reflected;
  if (exponent == 1.0) return c;
  return c.max(0.0).pow(1.0 / exponent);  // POV-Ray raises to 1/exponent (measured)
}

Integrator::Bend Integrator::bend_at(const SurfacePoint& s, const Vec3& n, const InteriorStack& stack) const {
  Bend b;
  b.f = interface_at(*s.crossing->prim, stack);
  b.eta = b.f.ior_from / b.f.ior_to;
  b.continued = std::abs(b.eta - 1.0) < 1e-9;
  // Heckbert's refraction formula; n faces the incoming ray.
  b.c1 = -s.d.dot(n);
  b.k = 1.0 - b.eta * b.eta * (1.0 - b.c1 * b.c1);
  return b;
}

// The ray continuing through a transparent surface: refracted when the ior changes, else
// straight on without using up a trace level (POV-Ray's "continued" ray). n is the top
// layer's normal, facing the incoming ray.
RGB Integrator::transmit(const SurfacePoint& s, const Vec3& n, const RGB& pass, const Depth& depth,
                         InteriorStack& stack, RenderContext& ctx) const {
  const Primitive& prim = *s.crossing->prim;
  const Bend b = bend_at(s, n, stack);
  const Interface& f = b.f;
  const Vec3& d = s.d;
  const double eta = b.eta, c1 = b.c1, k = b.k;
  const bool continued = b.continued;
  if (b.total()) {
    // Total internal reflection: a mirror ray, added unfiltered; the ray stays inside.
    ++ctx.stats.reflected_rays;
    const Vec3 r = d + 2.0 * c1 * n;
    return trace({s.p, r, s.crossing}, depth.level + 1, depth.weight, stack, ctx, nullptr);
  }
  if (continued && ctx.continued_depth >= kMaxContinuedRays) return RGB::Zero();
  // The stack beyond the surface, made in place and restored after (no allocation per ray).
  Medium left{};
  if (f.leaving) {
    left = stack[f.medium];
    stack.erase(stack.begin() + std::ptrdiff_t(f.medium));
  } else {
    stack.push_back({medium_key(prim), prim.interior ? prim.interior->ior : 1.0, prim.hollow});
  }
  ++ctx.stats.refracted_rays;
  RGB c;
  if (continued) {  // straight on, at the same level
    ++ctx.continued_depth;
    c = trace({s.p, d, s.crossing}, depth.level, depth.weight, stack, ctx, nullptr);
    --ctx.continued_depth;
  } else {
    const Vec3 t = (eta * d + (eta * c1 - std::sqrt(k)) * n).normalized();
    c = trace({s.p, t, s.crossing}, depth.level + 1, depth.weight, stack, ctx, nullptr);
  }
  if (f.leaving) stack.insert(stack.begin() + std::ptrdiff_t(f.medium), left);
  else stack.pop_back();
  return pass * c;
}

const Texture& resolve_layer(const Texture& tex, const PatternPoint& at, ThreadContext& ctx) {
  switch (tex.kind) {
    case Texture::Kind::List:
      return resolve_layer(*tex.list[size_t(tex.pattern.index(at, ctx))], at, ctx);
    case Texture::Kind::Map: {
      const std::shared_ptr<const Texture> *lo, *hi;
      double w;
      tex.textures.lookup(tex.pattern.value(at, ctx), lo, hi, w);
      return resolve_layer(w < 0.5 ? **lo : **hi, at, ctx);
    }
    case Texture::Kind::Average: {  // as a layer: its heaviest texture
      const auto& entries = tex.textures.entries;
      auto heaviest = std::max_element(entries.begin(), entries.end(),
                                       [](const auto& a, const auto& b) { return a.value < b.value; });
      return resolve_layer(*heaviest->item, at, ctx);
    }
    case Texture::Kind::Layered:  // a layered texture as a layer: its top layer
      return tex.list.empty() ? tex : resolve_layer(*tex.list.back(), at, ctx);
    case Texture::Kind::Plain:
      break;
  }
  return tex;
}

RGB shadow_filter(const Texture& tex, const PatternPoint& at, ThreadContext& ctx) {
  switch (tex.kind) {
    case Texture::Kind::Plain:
      return tex.pigment->eval(at, ctx).transmitted();
    case Texture::Kind::Layered: {
      RGB f = RGB::Ones();
      for (const auto& layer : tex.list) f *= shadow_filter(*layer, at, ctx);
      return f;
    }
    case Texture::Kind::List:
      return shadow_filter(*tex.list[size_t(tex.pattern.index(at, ctx))], at, ctx);
    case Texture::Kind::Map: {
      const std::shared_ptr<const Texture> *lo, *hi;
      double w;
      tex.textures.lookup(tex.pattern.value(at, ctx), lo, hi, w);
      const RGB a = shadow_filter(**lo, at, ctx);
      return w <= 0 ? a : RGB((1 - w) * a + w * shadow_filter(**hi, at, ctx));
    }
    case Texture::Kind::Average:
      return average_of(tex, [&](const Texture& t) { return shadow_filter(t, at, ctx); });
  }
  return RGB::Zero();
}

}  // namespace pss
