// julia_fractal's keywords for the shape registry: the algebras, every function keyword of
// core/shapes/implicit/julia_algebra.h (pwr takes its two values), and the numbers.
#include "core/shapes/implicit/julia_algebra.h"
#include "parser/shape_registry.h"

namespace pss {

std::vector<KeywordArg> julia_fractal_keywords() {
  std::vector<KeywordArg> k = {{"quaternion", KeywordType::Flag},   {"hypercomplex", KeywordType::Flag},
                               {"max_iteration", KeywordType::Float}, {"precision", KeywordType::Float},
                               {"slice", KeywordType::Values2}};
  const char* const* names = julia_function_names();
  for (int i = 0; i < kJuliaFunctionCount; ++i)
    k.push_back({names[i], i == static_cast<int>(JuliaFunction::Pwr) ? KeywordType::Call2 : KeywordType::Flag});
  return k;
}

}  // namespace pss
