// julia_fractal and parametric in the scene language: every keyword form (slice <n>, d;
// pwr(X, Y); precompute D x, y, z) loads, and bad ones fail with located messages.
#include <doctest/doctest.h>

#include "tests/parser_test_util.h"

using namespace pss;
using namespace pss::test;

TEST_CASE("julia_fractal: every keyword loads, in any order") {
  const Scene s = load37(
      "julia_fractal { <0, 0, 0, 0> max_iteration 5 hypercomplex pwr(2, 0.5) precision 10 slice <0, 0, 1, 1>, 0.5 }\n"
      "#declare J = julia_fractal { <-0.083, 0, -0.83, -0.025> quaternion cube }\n"
      "object { J scale 1.5 }");
  CHECK(s.objects.size() == 2);
  for (const char* f : {"exp", "reciprocal", "sin", "asin", "sinh", "asinh", "cos", "acos", "cosh", "acosh", "tan",
                        "atan", "tanh", "atanh", "ln"})
    CHECK(error_line37(std::string("julia_fractal { <0, 0, 0, 0> hypercomplex ") + f + " }").empty());
}

TEST_CASE("julia_fractal: bad forms are located errors") {
  CHECK(error_line37("julia_fractal { <1, 2, 3> }") ==
        "scene.pss:3:1: error: julia_fractal: the julia parameter must be a 4-D vector <x, y, z, w>, got 3 components");
  CHECK(error_line37("julia_fractal { <0, 0, 0, 0> sqr cube }") ==
        "scene.pss:3:1: error: julia_fractal: give one function, not both sqr and cube");
  CHECK(error_line37("julia_fractal { <0, 0, 0, 0> quaternion hypercomplex }") ==
        "scene.pss:3:1: error: julia_fractal: give quaternion or hypercomplex, not both");
  CHECK(error_line37("julia_fractal { <0, 0, 0, 0> hypercomplex pwr 2 }") ==
        "scene.pss:3:47: error: expected '(' after 'pwr', found '2'");
  CHECK(error_line37("julia_fractal { <0, 0, 0, 0> hypercomplex pwr(2 0) }") ==
        "scene.pss:3:49: error: expected ',' between the values of 'pwr', found '0'");
  CHECK(error_line37("julia_fractal { <0, 0, 0, 0> max_iteration 0 }") ==
        "scene.pss:3:1: error: julia_fractal: max_iteration must be from 1 to 100000, got 0");
}

TEST_CASE("parametric: the forms load; bad ones are located errors") {
  const Scene s = load37(
      "parametric { function { sin(u) * cos(v) }, function { sin(u) * sin(v) }, function { cos(u) }\n"
      "  <0, 0>, <pi, 2 * pi> contained_by { sphere { 0, 1.1 } } max_gradient 1.5 accuracy 0.002\n"
      "  precompute 10 x, y, z }\n"
      "parametric { function { u } function { v } function { 0 } <0, 0>, <1, 1> precompute 8, x }");
  CHECK(s.objects.size() == 2);
  CHECK(error_line37("parametric { function { u } function { v } <0, 0>, <1, 1> }") ==
        "scene.pss:3:59: error: expected argument 5 of 'parametric' (a vector), found '}'");
  CHECK(error_line37("parametric { function { u } function { v } function { 0 } <0, 0>, <1, 1> "
                     "contained_by { torus { 1, 0.2 } } }") ==
        "scene.pss:3:1: error: parametric: contained_by takes a box or a sphere, found 'torus'");
}

TEST_CASE("parametric: in an intersection it is warned of, as POV-Ray warns") {
  const std::string e = error_of(scene37(
      "intersection { parametric { function { u } function { v } function { 0 } <0, 0>, <1, 1> } sphere { 0, 1 } }\n"
      "#error \"stop\""));
  CHECK(e.find("scene.pss:3:16: warning: a parametric is a surface, not a solid: in an intersection or difference "
               "only its nearest hit counts (POV-Ray: \"Patch objects not allowed in intersection\")") !=
        std::string::npos);
}
