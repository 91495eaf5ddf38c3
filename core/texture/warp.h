// One warp { } applied to a pattern-space point (r3_4 "Warp"; the semantics measured against
// POV-Ray 3.7, see tests/test_texture_patterns_warps.cpp).
#pragma once

#include "core/texture/pattern.h"

namespace pss {

Vec3 apply_warp(const Warp& w, const Vec3& p, int noise_generator);

}  // namespace pss
