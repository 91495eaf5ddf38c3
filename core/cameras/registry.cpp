#include "core/cameras/registry.h"

namespace pss {

namespace {

using T = Camera::Type;
using A = AngleRule;
// In Camera::Type's order.
const CameraType kTypes[] = {
    {"perspective", 0, T::Perspective, perspective_ray, A::DirectionLength, false},
    {"orthographic", 0, T::Orthographic, orthographic_ray, A::DirectionLength, false},
    {"fisheye", 0, T::Fisheye, fisheye_ray, A::Stored, false},
    {"ultra_wide_angle", 0, T::UltraWideAngle, ultra_wide_angle_ray, A::Stored, false},
    {"omnimax", 0, T::Omnimax, omnimax_ray, A::Stored, false},
    {"panoramic", 0, T::Panoramic, panoramic_ray, A::Stored, false},
    {"cylinder", 1, T::Cylinder1, cylinder1_ray, A::Stored, true},
    {"cylinder", 2, T::Cylinder2, cylinder2_ray, A::Stored, true},
    {"cylinder", 3, T::Cylinder3, cylinder3_ray, A::Stored, true},
    {"cylinder", 4, T::Cylinder4, cylinder4_ray, A::Stored, true},
    {"spherical", 0, T::Spherical, spherical_ray, A::TwoAngles, false},
};

}  // namespace

std::span<const CameraType> all_camera_types() { return kTypes; }

const CameraType& camera_type(Camera::Type t) { return kTypes[static_cast<size_t>(t)]; }

const CameraType* find_camera_type(const std::string& keyword) {
  for (const CameraType& t : kTypes)
    if (keyword == t.keyword) return &t;
  return nullptr;
}

const CameraType* find_camera_type(const std::string& keyword, int number) {
  for (const CameraType& t : kTypes)
    if (keyword == t.keyword && number == t.number) return &t;
  return nullptr;
}

}  // namespace pss
