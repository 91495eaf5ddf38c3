// Point set surfaces: a scanned point cloud as a smooth MLS solid (Adamson & Alexa 2003).
// Public face of core/pss/: loading, normals, projection, intersector. No PCL/Embree types here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/math.h"
#include "core/pointcloud/point_cloud.h"
#include "core/shape.h"
#include "core/shape_args.h"

namespace pss {

// point_set { "file" feature_size h sphere_radius f precision e normals file|estimate
//             projection mls|apss }
std::unique_ptr<Shape> make_point_set(const ShapeArgs& args);

}  // namespace pss
