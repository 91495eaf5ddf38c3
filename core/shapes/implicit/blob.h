// blob { threshold t  sphere { c, r, [strength] s }  cylinder { a, b, r, [strength] s } ... }:
// the solid where the summed field of the components exceeds the threshold. A component's
// field is POV-Ray's s (1 - d^2 / r^2)^2 inside its radius (d: distance from a sphere's centre
// or a cylinder's axis segment; a cylinder has hemispherical caps) and 0 outside. Along a ray
// each piece's field is a quartic in t, so between the points where pieces start and stop
// acting the sum is one quartic, solved exactly (as POV-Ray does).
#pragma once

#include <memory>
#include <vector>

#include "core/shape.h"
#include "core/transform.h"

namespace pss {

struct BlobComponent {
  bool cylinder = false;
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();  // a sphere's centre; a cylinder's ends
  double radius = 1, strength = 1;
  Transform xf;  // the component's own transforms, component to blob space
};

struct BlobParams {
  std::vector<BlobComponent> components;
  double threshold = 1;
};

// The most components a blob may have (a scene claiming more is an error, not an allocation).
inline constexpr size_t kMaxBlobComponents = 1000000;

// Throws ShapeError on degenerate components (radius <= 0, a zero-length cylinder, ...).
// surface_id of a crossing: the component whose field contributes most there (per-component
// textures).
std::unique_ptr<Shape> make_blob(const BlobParams& params);

// The field of the blob at a blob-space point, and each component's share (for textures):
// weights[i] = component i's field there (negative components included).
double blob_field(const Shape& blob, const Vec3& p, std::vector<double>* weights);

}  // namespace pss
