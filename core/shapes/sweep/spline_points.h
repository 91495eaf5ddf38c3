// Reading the spline shapes' point lists from ShapeArgs, and turning prism and lathe points
// into curve pieces by POV-Ray's rules. Internal to core/shapes.
#pragma once

#include <string>
#include <vector>

#include "core/shape_args.h"
#include "core/shapes/sweep/curve2d.h"

namespace pss::sweep {

// The spline flag given (the last one written wins, as in POV-Ray; default linear).
SplineType spline_type(const ShapeArgs& args);
const char* spline_name(SplineType t);

// The declared count at positional value `index`: a whole number in [0, limit], else a
// ShapeError naming the shape. POV-Ray truncates the value, as do we.
int read_count(const ShapeArgs& args, int index, const char* shape, int limit);

// `n` 2-d points from positional value `first` on (<u, v>, or a number f meaning <f, f>);
// the values must be exactly first + n (a ShapeError says how many were given).
std::vector<Vec2> read_points(const ShapeArgs& args, int first, int n, const char* shape);

// Prism: POV-Ray's point-count rules, its sub-shape closing (a sub-shape ends where its first
// point comes back; an open linear prism is closed with a warning, another spline type left
// open makes the prism empty, also with a warning) and its spline pieces.
std::vector<CurveSegment> prism_segments(SplineType type, std::vector<Vec2> points, const ShapeArgs& args);

// Lathe: pieces of the profile (u = radius, v = height), POV-Ray's count rules.
std::vector<CurveSegment> lathe_segments(SplineType type, const std::vector<Vec2>& points);

}  // namespace pss::sweep
