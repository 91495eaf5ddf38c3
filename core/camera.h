// The camera after the scene language has resolved it: final location and basis vectors,
// projection, focal blur. Ray generation follows POV-Ray 3.7 (tests/test_render_reference.cpp
// compares renders with POV-Ray's own); each projection lives in core/cameras/.
#pragma once

#include <memory>

#include "core/math.h"
#include "core/ray.h"

namespace pss {

class MeshCamera;
class Normal;

struct Camera {
  // The projections of core/cameras/registry.cpp, in its order.
  enum class Type {
    Perspective, Orthographic, Fisheye, UltraWideAngle, Omnimax, Panoramic,
    Cylinder1, Cylinder2, Cylinder3, Cylinder4, Spherical
  };
  Type type = Type::Perspective;
  Vec3 location = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();
  Vec3 right = Vec3(1.33, 0, 0);
  Vec3 up = Vec3::UnitY();
  // The viewing angle in degrees of the projections that read it (fisheye, cylinder,
  // ultra_wide_angle, spherical: horizontal); v_angle: spherical's vertical one.
  double angle = 90, v_angle = 45;

  // Focal blur: aperture > 0 and blur_samples > 0 turn it on.
  double aperture = 0;
  Vec3 focal_point = Vec3::Zero();
  int blur_samples_min = 0, blur_samples = 0;
  double confidence = 0.9, variance = 1.0 / 128;
  // camera { normal { } }: every ray's direction is perturbed by it (null: none).
  std::shared_ptr<const Normal> normal;
  // mesh_camera { }: rays start on mesh faces, per pixel (core/cameras/mesh_camera.h); when
  // set, `type` and the vectors other than location.z and direction.z are not used.
  std::shared_ptr<const MeshCamera> mesh;

  bool focal_blur() const { return aperture > 0 && blur_samples > 0; }

  // The ray through image-plane offsets x0, y0 in [-0.5, 0.5] (x to the right, y up), unit
  // direction; false where the projection has none (outside a fisheye's circle: POV-Ray
  // leaves those pixels black). The camera normal is not applied here (it needs a thread
  // context; see Integrator::trace_camera_ray).
  bool make_ray(double x0, double y0, Ray& out) const;
  // The same for a projection that always has a ray (perspective, orthographic).
  Ray ray(double x0, double y0) const;
};

}  // namespace pss
