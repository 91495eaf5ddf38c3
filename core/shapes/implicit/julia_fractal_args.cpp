// julia_fractal's registry reader: its parameter, flags and keywords into JuliaFractalParams.
#include <cmath>

#include "core/shapes/implicit/julia_fractal.h"
#include "core/shapes/shape_util.h"

namespace pss {

using shapes_detail::fail;
using shapes_detail::num;

namespace {

// The one function keyword given (sqr when none); pwr(X, Y) is a keyword with two values.
JuliaFunction function_of(const ShapeArgs& args, std::complex<double>& power) {
  int found = -1;
  const char* const* names = julia_function_names();
  for (int i = 0; i < kJuliaFunctionCount; ++i) {
    const bool given = i == static_cast<int>(JuliaFunction::Pwr) ? args.keyword_numbers("pwr").has_value()
                                                                  : args.flag(names[i]);
    if (!given) continue;
    if (found >= 0)
      fail("julia_fractal", std::string("give one function, not both ") + names[found] + " and " + names[i]);
    found = i;
  }
  if (const auto xy = args.keyword_numbers("pwr")) power = {xy->at(0), xy->at(1)};
  return found < 0 ? JuliaFunction::Sqr : static_cast<JuliaFunction>(found);
}

}  // namespace

std::unique_ptr<Shape> make_julia_fractal(const ShapeArgs& args) {
  JuliaFractalParams p;
  JuliaIteration& it = p.iteration;
  const std::vector<double> param = args.coefficients(0);
  if (param.size() != 4)
    fail("julia_fractal", "the julia parameter must be a 4-D vector <x, y, z, w>, got " +
                              std::to_string(param.size()) + " components");
  for (size_t i = 0; i < 4; ++i) it.p[i] = param[i];
  if (args.flag("quaternion") && args.flag("hypercomplex"))
    fail("julia_fractal", "give quaternion or hypercomplex, not both");
  it.algebra = args.flag("hypercomplex") ? JuliaAlgebra::Hypercomplex : JuliaAlgebra::Quaternion;
  it.function = function_of(args, it.power);
  const double iterations = args.keyword_number("max_iteration").value_or(20);
  if (!(iterations >= 1 && iterations <= kMaxJuliaIterations))
    fail("julia_fractal", "max_iteration must be from 1 to " + std::to_string(kMaxJuliaIterations) + ", got " +
                              num(iterations));
  it.max_iteration = static_cast<int>(iterations);
  p.precision = args.keyword_number("precision").value_or(p.precision);
  if (const auto s = args.keyword_numbers("slice")) {
    if (s->size() != 5) fail("julia_fractal", "slice takes a 4-D normal <x, y, z, w> and a distance");
    for (size_t i = 0; i < 4; ++i) p.slice_normal[i] = s->at(i);
    p.slice_distance = s->at(4);
  }
  return make_julia_fractal(std::move(p));
}

}  // namespace pss
