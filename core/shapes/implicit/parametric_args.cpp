// parametric's registry reader: three functions, the (u, v) corners and the keywords.
#include <cmath>

#include "core/shapes/implicit/parametric.h"
#include "core/shapes/shape_util.h"

namespace pss {

std::unique_ptr<Shape> make_parametric(const ShapeArgs& args) {
  using shapes_detail::fail;
  ParametricParams p;
  for (int k = 0; k < 3; ++k) p.f[k] = args.function(k);
  const Vec3 a = args.vector(3), b = args.vector(4);
  p.u1 = a.x(), p.v1 = a.y(), p.u2 = b.x(), p.v2 = b.y();
  if (const auto c = args.keyword_object("contained_by")) p.container = container_of(*c, "parametric");
  p.max_gradient = args.keyword_number("max_gradient").value_or(p.max_gradient);
  p.accuracy = args.keyword_number("accuracy").value_or(p.accuracy);
  if (const auto depth = args.keyword_number("precompute")) {
    if (!(*depth >= 0 && *depth <= kMaxPrecomputeDepth))
      fail("parametric", "precompute's depth must be from 0 to " + std::to_string(kMaxPrecomputeDepth) + ", got " +
                             shapes_detail::num(*depth));
    p.precompute_depth = static_cast<int>(*depth);
    const std::string axes = args.keyword_word("precompute").value_or("");
    for (char c : axes) p.precompute_axis[c - 'x'] = true;
  }
  return make_parametric(std::move(p));
}

}  // namespace pss
