// Light sources, POV-Ray's model: point lights, spotlights and cylinder lights, parallel
// lights, optional fading and area-light shadows.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/math.h"

namespace pss {

class Object;

struct Light {
  enum class Kind { Point, Spot, Cylinder };
  Kind kind = Kind::Point;
  Vec3 position = Vec3::Zero();
  RGB color = RGB::Ones();
  double fade_distance = 0;  // fading applies when fade_power > 0 and fade_distance != 0
  double fade_power = 0;
  bool shadowless = false;
  bool media_attenuation = false;  // the fogs dim the light on its way (POV-Ray's keyword)
  // Spotlight and cylinder: the beam's axis runs from position to point_at. Spotlight:
  // radius and falloff are half-angles in degrees (full light inside radius, none past
  // falloff); cylinder: they are distances from the axis. tightness: cos(angle)^tightness
  // (spotlight), (1 - d / falloff)^tightness (cylinder).
  Vec3 point_at = Vec3::UnitZ();
  double radius = 30, falloff = 45, tightness = 0;
  // parallel: every ray from the light runs along position -> point_at, as from a plane
  // through position (POV-Ray: points on its far side are lit but take no shadow).
  bool parallel = false;
  // Area light: a grid of size1 x size2 points spanning axis1 x axis2 around position;
  // only shadow visibility is sampled (POV-Ray semantics). size1 = size2 = 1: point light.
  Vec3 axis1 = Vec3::Zero(), axis2 = Vec3::Zero();
  int size1 = 1, size2 = 1;
  // adaptive N: after N splits of the grid, a part whose four corner samples agree (colours
  // within 0.1 summed over r, g and b, measured on POV-Ray 3.7) takes their average instead
  // of being split further. kFullGrid (no adaptive keyword): every sample is taken.
  static constexpr int kFullGrid = 1 << 30;
  int adaptive = kFullGrid;
  // circular: each square ring of the grid pulled onto the circle (ellipse) of the axes;
  // orient (the parser makes such a light circular, as POV-Ray does): the axes turned to face
  // each lit point.
  bool circular = false, orient = false;
  // jitter: each sample moved within its grid cell, anywhere up to half a grid step either
  // way along each axis of more than one sample (measured on POV-Ray 3.7 with a pinhole:
  // uniform over the whole cell), before circular pulls it onto the circle. POV-Ray draws a
  // new random offset for every shadow test; ours are hashed (jitter_seed, sample_jitter) so
  // that images do not depend on the thread count.
  bool jitter = false;
  // projected_through { object }: light reaches a point only along rays that cross this
  // object (in world space, not in the scene); only what lies between the point and the
  // object's nearest crossing casts shadows (POV-Ray 3.7). Null: none.
  std::shared_ptr<const Object> projected_through;

  // Derived by prepare() once the light is in world space.
  Vec3 axis = Vec3::UnitZ();            // unit, position -> point_at
  double cos_radius = 0, cos_falloff = 0;  // spotlight

  void prepare();
  bool is_area() const { return size1 > 1 || size2 > 1; }
  bool directed() const { return kind != Kind::Point || parallel; }
  // Attenuation at distance d from the light (POV-Ray: 2 / (1 + (d/fd)^fp)).
  double attenuation(double d) const;
  // The share of the light a spotlight's cone or a cylinder's beam gives point p (1 for a
  // point light).
  double beam(const Vec3& p) const;
  // The area light's axes as seen from point `lit` (turned towards it under orient).
  struct AreaAxes {
    Vec3 axis1, axis2;
  };
  AreaAxes area_axes(const Vec3& lit) const;
  // Sample (u, v) of the grid, 0 <= u < size1, 0 <= v < size2, moved by (du, dv) grid steps
  // (jitter; each in [-0.5, 0.5)).
  Vec3 grid_point(int u, int v, const AreaAxes& axes, double du = 0, double dv = 0) const;
  // jitter's random numbers: a seed for the shadow tests of one lit point from one light (a
  // hash of the point and the light's index), and from it the offset of sample (u, v) along
  // axis 0 or 1, in [-0.5, 0.5).
  static uint64_t jitter_seed(const Vec3& lit, int light_index);
  double sample_jitter(uint64_t seed, int u, int v, int along) const;
};

// light_group { }: its lights light only its objects (which Primitive::light_group names), and
// the scene's lights light them too only under global_lights on (POV-Ray 3.7; every object
// still casts shadows from every light, measured).
struct LightGroup {
  std::vector<Light> lights;
  bool global_lights = false;
};

}  // namespace pss
