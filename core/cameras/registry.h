// The camera projections: one entry per POV-Ray camera type, each in its own file in this
// folder. The parser's camera keywords come from this table (parser/grammar.cpp).
#pragma once

#include <span>
#include <string>

#include "core/camera.h"

namespace pss {

// The ray through offsets x0, y0 in [-0.5, 0.5] (direction not yet normalised); false where
// the projection has none.
using ProjectFn = bool (*)(const Camera& c, double x0, double y0, Ray& out);

// How POV-Ray 3.7 resolves `angle` for a projection.
enum class AngleRule {
  DirectionLength,  // perspective: the direction is scaled so right spans the angle (< 180)
  Stored,           // fisheye, ultra_wide_angle, cylinder, panoramic, omnimax: kept as is
  TwoAngles,        // spherical: horizontal [, vertical], vertical defaulting to half
};

struct CameraType {
  const char* keyword;
  int number;  // cylinder's type 1-4 (the number written after the keyword); 0 otherwise
  Camera::Type type;
  ProjectFn project;
  AngleRule angle_rule;
  bool takes_number;  // the keyword is followed by a number (cylinder N)
};

std::span<const CameraType> all_camera_types();
// The entry for a type; every Camera::Type has one.
const CameraType& camera_type(Camera::Type t);
// The (first) entry for a keyword; null when it is no camera type.
const CameraType* find_camera_type(const std::string& keyword);
// cylinder N: the entry for keyword and number; null when there is none.
const CameraType* find_camera_type(const std::string& keyword, int number);

// The projections (each in core/cameras/<name>.cpp).
bool perspective_ray(const Camera& c, double x0, double y0, Ray& out);
bool orthographic_ray(const Camera& c, double x0, double y0, Ray& out);
bool fisheye_ray(const Camera& c, double x0, double y0, Ray& out);
bool ultra_wide_angle_ray(const Camera& c, double x0, double y0, Ray& out);
bool omnimax_ray(const Camera& c, double x0, double y0, Ray& out);
bool panoramic_ray(const Camera& c, double x0, double y0, Ray& out);
bool cylinder1_ray(const Camera& c, double x0, double y0, Ray& out);
bool cylinder2_ray(const Camera& c, double x0, double y0, Ray& out);
bool cylinder3_ray(const Camera& c, double x0, double y0, Ray& out);
bool cylinder4_ray(const Camera& c, double x0, double y0, Ray& out);
bool spherical_ray(const Camera& c, double x0, double y0, Ray& out);

}  // namespace pss
