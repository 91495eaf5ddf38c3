#include "parser/texture/pattern_registry.h"

#include "core/texture/patterns/patterns.h"

namespace pss {

namespace {

using P = PatternParamKind;

}  // namespace

const std::vector<PatternEntry>& all_patterns() {
  static const std::vector<PatternEntry> entries = {
      // List patterns, with POV-Ray's entries when none are written (measured for brick:
      // mortar rgb 0.5, brick rgb <0.6, 0.15, 0.15>; the others as r3_4 names them).
      {"checker", {}, {}, &make_checker, {{0, 0, 1}, {0, 1, 0}}},
      {"hexagon", {}, {}, &make_hexagon, {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}}},
      {"square", {}, {}, &make_square, {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}}},
      {"triangular", {}, {}, &make_triangular, {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {1, 0, 1}, {0, 1, 1}, {1, 1, 0}}},
      {"brick", {}, {{"brick_size", P::Expr}, {"mortar", P::Expr}}, &make_brick, {{0.5, 0.5, 0.5}, {0.6, 0.15, 0.15}}},
      // Continuous patterns with a colour map of their own (radial, bozo, marble, wood, agate,
      // mandel), measured on POV-Ray 3.7 renders: `pigment { P }` paired pixel by pixel with
      // `pigment { P color_map { [0 rgb 0] [1 rgb 1] } }` (16-bit output); every other
      // continuous pattern (spotted too, though it shares bozo's function) renders the grey ramp.
      // Formulas of the point.
      {"gradient", {{"orientation", P::Expr}}, {}, &make_gradient},
      {"onion", {}, {}, &make_onion},
      {"spherical", {}, {}, &make_spherical},
      {"cylindrical", {}, {}, &make_cylindrical},
      {"planar", {}, {}, &make_planar},
      {"boxed", {}, {}, &make_boxed},
      {"leopard", {}, {}, &make_leopard},
      {"radial", {}, {}, &make_radial, {}, {{0, 0, 1, 1}, {0.333, 1, 1, 0}, {0.666, 1, 0, 1}, {1, 0, 1, 1}}},
      // Noise.
      {"bozo", {}, {}, &make_bozo, {},
       {{0.4, 1, 1, 1}, {0.4, 0, 1, 0}, {0.6, 0, 1, 0}, {0.6, 0, 0, 1}, {0.8, 0, 0, 1}, {0.8, 1, 0, 0}}},
      {"spotted", {}, {}, &make_bozo},
      {"bumps", {}, {}, &make_bumps},
      {"dents", {}, {}, &make_dents},
      {"granite", {}, {}, &make_granite},
      {"wrinkles", {}, {}, &make_wrinkles},
      // Bands with their own turbulence.
      {"marble", {}, {}, &make_marble, {}, {{0, 0.9, 0.8, 0.8}, {0.9, 0.9, 0.08, 0.08}, {0.9, 0, 0, 0}}},
      {"wood", {}, {}, &make_wood, {}, {{0.6, 0.666, 0.312, 0.2}, {0.6, 0.4, 0.1333, 0.066}}},
      {"agate", {}, {{"agate_turb", P::Expr}}, &make_agate, {},
       {{0, 1, 1, 1}, {0.5, 0.95, 0.75, 0.5}, {0.5, 0.9, 0.7, 0.5}, {0.6, 0.9, 0.7, 0.4}, {0.6, 1, 0.7, 0.4},
        {1, 0.6, 0.3, 0}}},
      {"spiral1", {{"arms", P::Expr}}, {}, &make_spiral1},
      {"spiral2", {{"arms", P::Expr}}, {}, &make_spiral2},
      // Cells.
      {"crackle", {}, {{"form", P::Expr}, {"metric", P::Expr}, {"offset", P::Expr}, {"solid", P::Flag}},
       &make_crackle},
      {"cells", {}, {}, &make_cells},
      // Tiles in the x-z plane: tiling N, N from 1 to 27.
      {"tiling", {{"number", P::Expr}}, {}, &make_tiling},
      // A polyform tile paving the x-z plane.
      {"pavement", {},
       {{"number_of_sides", P::Expr}, {"number_of_tiles", P::Expr}, {"pattern", P::Expr}, {"exterior", P::Expr},
        {"interior", P::Expr}, {"form", P::Expr}},
       &make_pavement},
      {"facets", {}, {{"coords", P::Expr}, {"size", P::Expr}}, &make_facets},
      // Fractals: interior/exterior TYPE, FACTOR.
      {"mandel", {{"iterations", P::Expr}},
       {{"exponent", P::Expr}, {"interior", P::Exprs2}, {"exterior", P::Exprs2}}, &make_mandel, {},
       {{0.001, 0, 0, 0}, {0.001, 0, 1, 1}, {0.012, 1, 1, 0}, {0.015, 1, 0, 1}, {0.1, 0, 1, 1}}},
      {"julia", {{"complex", P::Expr}, {"iterations", P::Expr}},
       {{"exponent", P::Expr}, {"interior", P::Exprs2}, {"exterior", P::Exprs2}}, &make_julia},
      // magnet TYPE mandel ITERATIONS | magnet TYPE julia COMPLEX, ITERATIONS
      {"magnet", {{"type", P::Expr}, {"form", P::Word}, {"first", P::Expr}, {"second", P::Expr, true}},
       {{"interior", P::Exprs2}, {"exterior", P::Exprs2}}, &make_magnet},
      // Waves.
      {"ripples", {}, {}, &make_ripples},
      {"waves", {}, {}, &make_waves},
      {"quilted", {}, {{"control0", P::Expr}, {"control1", P::Expr}}, &make_quilted},
      // Of the surface: slope { <direction> [, lo, hi] [altitude <a> [, lo, hi]] } (the braces
      // and altitude's three values need the parser: numbers("altitude") = {ax, ay, az[, lo, hi]}); aoi.
      {"slope", {{"direction", P::Expr}, {"lo_slope", P::Expr, true}, {"hi_slope", P::Expr, true}},
       {{"altitude", P::Expr}}, &make_slope},
      {"aoi", {}, {}, &make_aoi},
      // density_file df3 "file" [interpolate N]: `file` is a string, read with word().
      {"density_file", {{"format", P::Word}, {"file", P::Expr}}, {{"interpolate", P::Expr}}, &make_density_file},
      // function { expression of x, y, z } (parser/function/).
      {"function", {{"function", P::Function}}, {}, &make_function_pattern},
  };
  return entries;
}

const PatternParam* PatternEntry::find_keyword(const std::string& w) const {
  for (const auto& k : keywords)
    if (w == k.name) return &k;
  return nullptr;
}

const PatternEntry* find_pattern(const std::string& keyword) {
  for (const auto& e : all_patterns())
    if (keyword == e.keyword) return &e;
  return nullptr;
}

}  // namespace pss
