#include "parser/shape_registry.h"

#include "core/pss/point_set.h"
#include "core/shapes/implicit/isosurface.h"
#include "core/shapes/implicit/julia_fractal.h"
#include "core/shapes/implicit/parametric.h"
#include "core/shapes/shapes.h"
#include "core/shapes/mesh/bicubic_patch.h"
#include "core/shapes/mesh/mesh_shape.h"
#include "core/shapes/sweep/sweep_shapes.h"

namespace pss {

namespace {

using A = ArgType;
using K = KeywordType;

}  // namespace

const std::vector<ShapeEntry>& all_shapes() {
  static const std::vector<ShapeEntry> entries = {
      {"sphere", {{A::Vector}, {A::Float}}, {}, &make_sphere},
      {"box", {{A::Vector}, {A::Vector}}, {}, &make_box},
      {"plane", {{A::Vector}, {A::Float}}, {}, &make_plane},
      {"cylinder", {{A::Vector}, {A::Vector}, {A::Float}}, {{"open", K::Flag}}, &make_cylinder},
      {"cone", {{A::Vector}, {A::Float}, {A::Vector}, {A::Float}}, {{"open", K::Flag}}, &make_cone},
      {"torus", {{A::Float}, {A::Float}}, {}, &make_torus},
      {"quadric", {{A::Vector}, {A::Vector}, {A::Vector}, {A::Float}}, {}, &make_quadric},
      {"cubic", {{A::Coefficients}}, {{"sturm", K::Flag}}, &make_cubic, true},
      {"quartic", {{A::Coefficients}}, {{"sturm", K::Flag}}, &make_quartic, true},
      {"poly", {{A::Float}, {A::Coefficients}}, {{"sturm", K::Flag}}, &make_poly, true},
      {"disc", {{A::Vector}, {A::Vector}, {A::Float}, {A::Float, "hole_radius"}}, {}, &make_disc},
      {"triangle", {{A::Vector}, {A::Vector}, {A::Vector}}, {}, &make_triangle, true},
      {"smooth_triangle", {{A::Vector}, {A::Vector}, {A::Vector}, {A::Vector}, {A::Vector}, {A::Vector}}, {}, &make_smooth_triangle, true},
      {"isosurface",
       {{A::Function}},
       {{"contained_by", K::Object},
        {"threshold", K::Float},
        {"accuracy", K::Float},
        {"max_gradient", K::Float},
        {"evaluate", K::Floats3},
        {"open", K::Flag},
        {"max_trace", K::Float},
        {"all_intersections", K::Flag}},
       &make_isosurface,
       true},
      // Its components have a body of their own: parser/shapes/eval_blob.cpp builds it.
      {"blob", {}, {}, nullptr, true},
      {"height_field", {}, {}, nullptr, true},  // parser/shapes/eval_height_field.cpp
      {"point_set",
       {{A::String}},
       {{"feature_size", K::Float},
        {"sphere_radius", K::Float},
        {"precision", K::Float},
        {"normals", K::Word},
        {"projection", K::Word},
        {"weight", K::Word}},
       &make_point_set,
       true},
      {"prism",
       {{A::Values}},
       {{"linear_spline", K::Flag, true}, {"quadratic_spline", K::Flag, true}, {"cubic_spline", K::Flag, true},
        {"bezier_spline", K::Flag, true}, {"linear_sweep", K::Flag, true}, {"conic_sweep", K::Flag, true},
        {"open", K::Flag}, {"sturm", K::Flag}},
       &make_prism,
       true},
      {"lathe",
       {{A::Values}},
       {{"linear_spline", K::Flag, true}, {"quadratic_spline", K::Flag, true}, {"cubic_spline", K::Flag, true},
        {"bezier_spline", K::Flag, true}, {"sturm", K::Flag}},
       &make_lathe,
       true},
      {"sor", {{A::Values}}, {{"open", K::Flag}, {"sturm", K::Flag}}, &make_sor, true},
      {"superellipsoid", {{A::Vector}}, {}, &make_superellipsoid, true},
      {"sphere_sweep",
       {{A::Values}},
       {{"linear_spline", K::Flag, true}, {"b_spline", K::Flag, true}, {"cubic_spline", K::Flag, true},
        {"tolerance", K::Float}},
       &make_sphere_sweep,
       true},
      {"text", {{A::String}, {A::String}, {A::Float}, {A::Vector}}, {{"ttf", K::Flag, true}}, &make_text, true},
      // uv_vectors' 4 corners, when given, lead the Values list, before the 16 points.
      {"bicubic_patch",
       {{A::Values}},
       {{"type", K::Float, true}, {"flatness", K::Float, true}, {"u_steps", K::Float, true},
        {"v_steps", K::Float, true}, {"accuracy", K::Float, true}, {"uv_vectors", K::Flag, true}},
       &make_bicubic_patch,
       true},
      {"ovus", {{A::Float}, {A::Float}}, {}, &make_ovus},
      {"julia_fractal", {{A::Coefficients}}, julia_fractal_keywords(), &make_julia_fractal, true},
      {"parametric",
       {{A::Function}, {A::Function}, {A::Function}, {A::Vector}, {A::Vector}},
       {{"contained_by", K::Object}, {"max_gradient", K::Float}, {"accuracy", K::Float}, {"precompute", K::FloatAxes}},
       &make_parametric,
       true},
  };
  return entries;
}

const KeywordArg* ShapeEntry::find_keyword(const std::string& w) const {
  for (const auto& k : keywords)
    if (w == k.word) return &k;
  return nullptr;
}

const ShapeEntry* find_shape(const std::string& keyword) {
  for (const auto& e : all_shapes())
    if (keyword == e.keyword) return &e;
  return nullptr;
}

}  // namespace pss
