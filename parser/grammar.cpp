#include "parser/grammar.h"

#include <set>

#include "core/cameras/registry.h"
#include "parser/texture/pattern_registry.h"
#include "parser/shape_registry.h"

namespace pss {

namespace {

struct Entry {
  const char* word;
  Arg arg;
  Ctx sub = Ctx::Top;
};

// The statements that open a body, with the body's context. Primitives come from the shape
// registry.
const Entry kObjects[] = {{"union", Arg::Block, Ctx::Csg},          {"merge", Arg::Block, Ctx::Csg},
                          {"intersection", Arg::Block, Ctx::Csg},   {"difference", Arg::Block, Ctx::Csg},
                          {"object", Arg::Block, Ctx::ObjectRef},   {"light_source", Arg::Block, Ctx::Light},
                          {"mesh", Arg::Block, Ctx::Mesh},          {"mesh2", Arg::Block, Ctx::Mesh2},
                          {"polygon", Arg::Block, Ctx::Polygon},
                          {"light_group", Arg::Block, Ctx::LightGroup}};
const Entry kTopBlocks[] = {{"camera", Arg::Block, Ctx::Camera},
                            {"background", Arg::Block, Ctx::Background},
                            {"global_settings", Arg::Block, Ctx::Globals},
                            {"sky_sphere", Arg::Block, Ctx::SkySphere},
                            {"fog", Arg::Block, Ctx::Fog},
                            {"rainbow", Arg::Block, Ctx::Rainbow}};
// The top-level statements a #declare may hold (camera { Name }, fog { Name }, ...).
const char* const kDeclarableTop[] = {"camera", "sky_sphere", "fog"};

const Entry kTransforms[] = {{"translate", Arg::Expr}, {"rotate", Arg::Expr},
                             {"scale", Arg::Expr},     {"matrix", Arg::Expr},
                             {"transform", Arg::ExprOrBlock, Ctx::Transform}};

// transform { ... inverse }: what a transform block takes besides transforms.
const Entry kTransformBody[] = {{"inverse", Arg::None}};

const Entry kModifiers[] = {
    {"texture", Arg::Block, Ctx::Texture},   {"pigment", Arg::Block, Ctx::Pigment},
    {"finish", Arg::Block, Ctx::Finish},     {"interior", Arg::Block, Ctx::Interior},
    {"normal", Arg::Block, Ctx::Normal},     {"material", Arg::Block, Ctx::Material},
    {"interior_texture", Arg::Block, Ctx::Texture},
    {"no_shadow", Arg::None},                {"hollow", Arg::OptExpr},
    {"inverse", Arg::None},                  {"clipped_by", Arg::Block, Ctx::Clip},
    {"bounded_by", Arg::Block, Ctx::Clip},   {"sturm", Arg::None},
    {"no_image", Arg::OptExpr},              {"no_reflection", Arg::OptExpr},
    {"double_illuminate", Arg::OptExpr},     {"no_radiosity", Arg::OptExpr},
    {"uv_mapping", Arg::None}};

// mesh and mesh2 (parser/shapes/eval_mesh.cpp): their own keywords, besides modifiers.
const Entry kMesh[] = {{"inside_vector", Arg::Expr}, {"hierarchy", Arg::OptExpr}};
const Entry kMesh2[] = {{"vertex_vectors", Arg::Block, Ctx::MeshList}, {"normal_vectors", Arg::Block, Ctx::MeshList},
                        {"uv_vectors", Arg::Block, Ctx::MeshList},     {"texture_list", Arg::Block, Ctx::MeshList},
                        {"face_indices", Arg::Block, Ctx::MeshList},   {"normal_indices", Arg::Block, Ctx::MeshList},
                        {"uv_indices", Arg::Block, Ctx::MeshList},     {"inside_vector", Arg::Expr},
                        {"hierarchy", Arg::OptExpr}};
const Entry kMeshList[] = {{"texture", Arg::Block, Ctx::Texture}};
// blob { threshold t  sphere { }  cylinder { }  component s, r, <c>  hierarchy [b]  sturm [b] }
// (parser/shapes/eval_blob.cpp); its components take strength and the modifiers.
const Entry kBlob[] = {{"threshold", Arg::Expr},           {"hierarchy", Arg::OptExpr},
                       {"sturm", Arg::OptExpr},            {"component", Arg::Exprs3},
                       {"sphere", Arg::Block, Ctx::BlobComponent}, {"cylinder", Arg::Block, Ctx::BlobComponent}};

// height_field { [type] "file" [gamma g] | function W, H { F }  smooth  water_level w
//                hierarchy [b] } (parser/shapes/eval_height_field.cpp)
const Entry kHeightField[] = {{"smooth", Arg::None}, {"water_level", Arg::Expr}, {"hierarchy", Arg::OptExpr}};

// light_group { objects lights global_lights [b] transforms } (parser/eval_light_group.cpp)
const Entry kLightGroup[] = {{"global_lights", Arg::OptExpr}};

// Inside clipped_by / bounded_by, besides objects: the other one's objects.
const Entry kClip[] = {{"clipped_by", Arg::None}, {"bounded_by", Arg::None}};

// The blocks a #declare (or a macro's value) may hold besides objects.
const Entry kDeclarable[] = {
    {"texture", Arg::Block, Ctx::Texture},  {"pigment", Arg::Block, Ctx::Pigment},
    {"finish", Arg::Block, Ctx::Finish},    {"interior", Arg::Block, Ctx::Interior},
    {"normal", Arg::Block, Ctx::Normal},    {"material", Arg::Block, Ctx::Material},
    {"color_map", Arg::Block, Ctx::Map},    {"colour_map", Arg::Block, Ctx::Map},
    {"pigment_map", Arg::Block, Ctx::Map},  {"normal_map", Arg::Block, Ctx::Map},
    {"slope_map", Arg::Block, Ctx::Map},    {"texture_map", Arg::Block, Ctx::Map},
    {"transform", Arg::Block, Ctx::Transform}, {"spline", Arg::Block, Ctx::Spline}};

// spline { [Name] [type] t1, <v1> ... }: its type keywords (the points are expressions).
const Entry kSpline[] = {{"linear_spline", Arg::None}, {"quadratic_spline", Arg::None},
                         {"cubic_spline", Arg::None},  {"natural_spline", Arg::None}};

// The projections (perspective, fisheye, cylinder N, ...) come from the camera registry
// (core/cameras/registry.cpp).
const Entry kCamera[] = {
    {"location", Arg::Expr},     {"look_at", Arg::Expr},      {"angle", Arg::OptExprs2},
    {"right", Arg::Expr},        {"up", Arg::Expr},           {"sky", Arg::Expr},
    {"direction", Arg::Expr},    {"aperture", Arg::Expr},     {"focal_point", Arg::Expr},
    {"blur_samples", Arg::OptExprs2}, {"confidence", Arg::Expr}, {"variance", Arg::Expr},
    {"normal", Arg::Block, Ctx::Normal}, {"mesh_camera", Arg::Block, Ctx::MeshCamera}};

// mesh_camera { rays_per_pixel distribution [max_distance] mesh { } | mesh2 { } ... [smooth] }
// (parser/eval_mesh_camera.cpp): the numbers and meshes are positional, smooth the keyword.
const Entry kMeshCamera[] = {{"smooth", Arg::None}};

const Entry kLight[] = {
    {"fade_distance", Arg::Expr}, {"fade_power", Arg::Expr}, {"shadowless", Arg::None},
    {"area_light", Arg::Exprs4},  {"jitter", Arg::None},     {"adaptive", Arg::Expr},
    {"circular", Arg::None},      {"orient", Arg::None},     {"spotlight", Arg::None},
    {"cylinder", Arg::None},      {"parallel", Arg::None},   {"point_at", Arg::Expr},
    {"radius", Arg::Expr},        {"falloff", Arg::Expr},    {"tightness", Arg::Expr},
    {"looks_like", Arg::Block, Ctx::ObjectRef}, {"projected_through", Arg::Block, Ctx::ObjectRef},
    {"media_interaction", Arg::OptExpr},
    {"media_attenuation", Arg::OptExpr}, {"area_illumination", Arg::OptExpr}};

// sky_sphere { [Name] pigment { } ... [emission colour] transforms }
const Entry kSkySphere[] = {{"pigment", Arg::Block, Ctx::Pigment}, {"emission", Arg::Expr}};

// fog { [Name] [distance] colour fog_type n distance d fog_offset f fog_alt f up v
//       turbulence v turb_depth f octaves n omega f lambda f transforms }
const Entry kFog[] = {{"fog_type", Arg::Expr},   {"distance", Arg::Expr},   {"fog_offset", Arg::Expr},
                      {"fog_alt", Arg::Expr},    {"up", Arg::Expr},         {"turbulence", Arg::Expr},
                      {"turb_depth", Arg::Expr}, {"octaves", Arg::Expr},    {"omega", Arg::Expr},
                      {"lambda", Arg::Expr}};

// rainbow { direction v angle f width f distance f color_map { } jitter f up v arc_angle f
//           falloff_angle f }
const Entry kRainbow[] = {{"direction", Arg::Expr},     {"angle", Arg::Expr},     {"width", Arg::Expr},
                          {"distance", Arg::Expr},      {"jitter", Arg::Expr},    {"up", Arg::Expr},
                          {"arc_angle", Arg::Expr},     {"falloff_angle", Arg::Expr},
                          {"color_map", Arg::Block, Ctx::Map}, {"colour_map", Arg::Block, Ctx::Map}};

const Entry kGlobals[] = {{"max_trace_level", Arg::Expr},
                          {"adc_bailout", Arg::Expr},
                          {"assumed_gamma", Arg::Expr},
                          {"ambient_light", Arg::Expr},
                          {"noise_generator", Arg::Expr},
                          {"charset", Arg::Word},
                          {"hf_gray_16", Arg::OptExpr},
                          {"number_of_waves", Arg::Expr},
                          {"irid_wavelength", Arg::Expr}};

const Entry kTexture[] = {{"pigment", Arg::Block, Ctx::Pigment},
                          {"normal", Arg::Block, Ctx::Normal},
                          {"finish", Arg::Block, Ctx::Finish},
                          {"texture_map", Arg::Block, Ctx::Map},
                          {"average", Arg::None},
                          {"material_map", Arg::Block, Ctx::Image},
                          {"tiles", Arg::Block, Ctx::Tiles}};
// tiles { texture { } ... tile2 texture { } ... }: POV-Ray's old checker of two textures.
const Entry kTiles[] = {{"texture", Arg::Block, Ctx::Texture}, {"tile2", Arg::None}};

// What every pattern takes, in pigments, normals and textures (patterns themselves and
// their own keywords come from the pattern registry).
const Entry kPatternModifiers[] = {
    {"turbulence", Arg::Expr},   {"octaves", Arg::Expr},       {"omega", Arg::Expr},
    {"lambda", Arg::Expr},       {"frequency", Arg::Expr},     {"phase", Arg::Expr},
    {"ramp_wave", Arg::None},    {"triangle_wave", Arg::None}, {"sine_wave", Arg::None},
    {"scallop_wave", Arg::None}, {"cubic_wave", Arg::None},    {"poly_wave", Arg::OptExpr},
    {"noise_generator", Arg::Expr}, {"warp", Arg::Block, Ctx::Warp},
    {"uv_mapping", Arg::None},   {"image_pattern", Arg::Block, Ctx::Image},
    {"pigment_pattern", Arg::Block, Ctx::Pigment},
    {"object", Arg::Block, Ctx::ObjectPattern}};

// The object pattern's entries after its object (colours are expressions).
const Entry kObjectPattern[] = {{"pigment", Arg::Block, Ctx::Pigment},
                                {"normal", Arg::Block, Ctx::Normal},
                                {"texture", Arg::Block, Ctx::Texture}};

const Entry kPigment[] = {{"color_map", Arg::Block, Ctx::Map},  {"colour_map", Arg::Block, Ctx::Map},
                          {"pigment_map", Arg::Block, Ctx::Map}, {"quick_color", Arg::Expr},
                          {"quick_colour", Arg::Expr},           {"average", Arg::None},
                          {"image_map", Arg::Block, Ctx::Image}};

const Entry kNormal[] = {{"normal_map", Arg::Block, Ctx::Map}, {"slope_map", Arg::Block, Ctx::Map},
                         {"bump_size", Arg::Expr},             {"accuracy", Arg::Expr},
                         {"no_bump_scale", Arg::OptExpr},      {"average", Arg::None},
                         {"bump_map", Arg::Block, Ctx::Image}};

// The body of image_map, bump_map and image_pattern after the file (the type keyword, the
// file name, gamma and premultiplied are read before these: Parser::positional_args).
const Entry kImage[] = {{"map_type", Arg::Expr},     {"once", Arg::None},
                        {"interpolate", Arg::Expr},  {"use_color", Arg::None},
                        {"use_colour", Arg::None},   {"use_index", Arg::None},
                        {"use_alpha", Arg::None},    {"bump_size", Arg::Expr},
                        {"filter", Arg::PaletteAmount}, {"transmit", Arg::PaletteAmount},
                        {"texture", Arg::Block, Ctx::Texture}};  // material_map's textures

const Entry kMaterial[] = {{"texture", Arg::Block, Ctx::Texture}, {"interior", Arg::Block, Ctx::Interior},
                           {"interior_texture", Arg::Block, Ctx::Texture}};

const Entry kWarp[] = {
    {"turbulence", Arg::Expr},  {"octaves", Arg::Expr},     {"omega", Arg::Expr},
    {"lambda", Arg::Expr},      {"repeat", Arg::Expr},      {"offset", Arg::Expr},
    {"flip", Arg::Expr},        {"black_hole", Arg::Exprs2}, {"strength", Arg::Expr},
    {"falloff", Arg::Expr},     {"inverse", Arg::None},     {"cylindrical", Arg::None},
    {"spherical", Arg::None},   {"toroidal", Arg::None},    {"planar", Arg::OptExprs2},
    {"orientation", Arg::Expr}, {"dist_exp", Arg::Expr},    {"major_radius", Arg::Expr}};

const Entry kDefault[] = {{"texture", Arg::Block, Ctx::Texture}, {"pigment", Arg::Block, Ctx::Pigment},
                          {"finish", Arg::Block, Ctx::Finish},   {"normal", Arg::Block, Ctx::Normal}};

const Entry kFinish[] = {
    {"ambient", Arg::Expr},           {"diffuse", Arg::AlbedoExprs},
    {"brilliance", Arg::Expr},        {"phong", Arg::AlbedoExprs},
    {"phong_size", Arg::Expr},        {"specular", Arg::AlbedoExprs},
    {"roughness", Arg::Expr},         {"reflection", Arg::ExprOrBlock, Ctx::Reflection},
    {"reflection_exponent", Arg::Expr}, {"metallic", Arg::OptExpr},
    {"emission", Arg::Expr},          {"crand", Arg::Expr},
    {"conserve_energy", Arg::None}, {"irid", Arg::Block, Ctx::Irid}};

// reflection { [min,] max [fresnel [b]] [falloff f] [exponent e] [metallic [m]] }
const Entry kReflection[] = {{"fresnel", Arg::OptExpr},
                             {"falloff", Arg::Expr},
                             {"exponent", Arg::Expr},
                             {"metallic", Arg::OptExpr}};

// irid { amount [thickness t] [turbulence t] }
const Entry kIrid[] = {{"thickness", Arg::Expr}, {"turbulence", Arg::Expr}};

const Entry kInterior[] = {{"ior", Arg::Expr},           {"fade_distance", Arg::Expr},
                           {"fade_power", Arg::Expr},    {"fade_color", Arg::Expr},
                           {"fade_colour", Arg::Expr},   {"dispersion", Arg::Expr},
                           {"dispersion_samples", Arg::Expr}, {"caustics", Arg::Expr}};

template <size_t N>
bool look(const Entry (&table)[N], const std::string& word, Rule& out) {
  for (const Entry& e : table)
    if (word == e.word) {
      out = {e.arg, e.sub};
      return true;
    }
  return false;
}

// A pattern of the registry, or a keyword some registered pattern takes (the evaluator
// checks that it belongs to the body's pattern).
bool look_pattern(const std::string& word, Rule& out) {
  if (find_pattern(word)) {
    out = {Arg::Pattern, Ctx::Top};
    return true;
  }
  for (const PatternEntry& p : all_patterns())
    if (const PatternParam* k = p.find_keyword(word)) {
      switch (k->kind) {
        case PatternParamKind::Flag: out = {Arg::None, Ctx::Top}; break;
        case PatternParamKind::Expr: out = {Arg::Expr, Ctx::Top}; break;
        case PatternParamKind::Exprs2: out = {Arg::Exprs2, Ctx::Top}; break;
        case PatternParamKind::Word: out = {Arg::Word, Ctx::Top}; break;
        case PatternParamKind::Function: out = {Arg::Expr, Ctx::Top}; break;  // no pattern keyword is one yet
      }
      return true;
    }
  return false;
}

bool look_pattern_body(const std::string& word, Rule& out) {
  return look(kPatternModifiers, word, out) || look(kTransforms, word, out) || look_pattern(word, out);
}

}  // namespace

bool holds_pattern(Ctx c) { return c == Ctx::Pigment || c == Ctx::Normal || c == Ctx::Texture; }

bool find_rule(Ctx ctx, const std::string& shape_keyword, const std::string& word, Rule& out) {
  switch (ctx) {
    case Ctx::Shape:
      if (const ShapeEntry* s = find_shape(shape_keyword))
        if (const KeywordArg* k = s->find_keyword(word)) {
          out.arg = k->type == KeywordType::Flag ? Arg::None
                    : k->type == KeywordType::Word ? Arg::Word
                    : k->type == KeywordType::Object ? Arg::Block
                    : k->type == KeywordType::Floats3 ? Arg::Exprs3
                    : k->type == KeywordType::Values2 ? Arg::Exprs2
                    : k->type == KeywordType::Call2 ? Arg::ParenExprs2
                    : k->type == KeywordType::FloatAxes ? Arg::ExprAxes
                                                    : Arg::Expr;
          if (k->type == KeywordType::Object) out.sub = Ctx::Clip;
          return true;
        }
      return look(kTransforms, word, out) || look(kModifiers, word, out);
    case Ctx::Csg:
    case Ctx::ObjectRef:
    case Ctx::Polygon:
      return look(kTransforms, word, out) || look(kModifiers, word, out);
    case Ctx::Mesh:
      return look(kMesh, word, out) || look(kTransforms, word, out) || look(kModifiers, word, out);
    case Ctx::Mesh2:
      return look(kMesh2, word, out) || look(kTransforms, word, out) || look(kModifiers, word, out);
    case Ctx::MeshList:
      return look(kMeshList, word, out);
    case Ctx::Blob:
      return look(kBlob, word, out) || look(kTransforms, word, out) || look(kModifiers, word, out);
    case Ctx::BlobComponent:
      return look(kTransforms, word, out) || look(kModifiers, word, out);
    case Ctx::HeightField:
      return look(kHeightField, word, out) || look(kTransforms, word, out) || look(kModifiers, word, out);
    case Ctx::Camera:
      if (const CameraType* t = find_camera_type(word)) {
        out = {t->takes_number ? Arg::Expr : Arg::None, Ctx::Top};
        return true;
      }
      return look(kCamera, word, out) || look(kTransforms, word, out);
    case Ctx::MeshCamera:
      return look(kMeshCamera, word, out);
    case Ctx::SkySphere:
      return look(kSkySphere, word, out) || look(kTransforms, word, out);
    case Ctx::Fog:
      return look(kFog, word, out) || look(kTransforms, word, out);
    case Ctx::Rainbow:
      return look(kRainbow, word, out);
    case Ctx::Light:
      return look(kLight, word, out) || look(kTransforms, word, out);
    case Ctx::Globals:
      return look(kGlobals, word, out);
    case Ctx::Texture:
      return look(kTexture, word, out) || look_pattern_body(word, out);
    case Ctx::Pigment:
      return look(kPigment, word, out) || look_pattern_body(word, out);
    case Ctx::Normal:
      return look(kNormal, word, out) || look_pattern_body(word, out);
    case Ctx::Material:
      return look(kMaterial, word, out) || look(kTransforms, word, out);
    case Ctx::Warp:
      return look(kWarp, word, out);
    case Ctx::Default:
      return look(kDefault, word, out);
    case Ctx::Image:  // transforms: material_map's
      return look(kImage, word, out) || look(kTransforms, word, out);
    case Ctx::Finish:
      return look(kFinish, word, out);
    case Ctx::Reflection:
      return look(kReflection, word, out);
    case Ctx::Interior:
      return look(kInterior, word, out);
    case Ctx::Irid:
      return look(kIrid, word, out);
    case Ctx::Clip:
      return look(kClip, word, out);
    case Ctx::Transform:
      return look(kTransforms, word, out) || look(kTransformBody, word, out);
    case Ctx::Spline:
      return look(kSpline, word, out);
    case Ctx::LightGroup:
      return look(kLightGroup, word, out) || look(kTransforms, word, out);
    case Ctx::Tiles:
      return look(kTiles, word, out);
    case Ctx::ObjectPattern:
      return look(kObjectPattern, word, out);
    case Ctx::Top:
    case Ctx::Background:
    case Ctx::MacroExpr:
    case Ctx::Map:
    case Ctx::FileWrite:  // #write's values: expressions and directives, no keywords
      return false;
  }
  return false;
}

bool is_object_keyword(const std::string& w) {
  Rule r;
  return find_shape(w) || look(kObjects, w, r);
}

Ctx object_context(const std::string& w) {
  Rule r;
  if (w == "blob") return Ctx::Blob;  // components in its body (kBlob)
  if (w == "height_field") return Ctx::HeightField;
  if (find_shape(w)) return Ctx::Shape;
  return look(kObjects, w, r) ? r.sub : Ctx::Top;
}

bool top_block_context(const std::string& w, Ctx& out) {
  Rule r;
  if (!look(kTopBlocks, w, r)) return false;
  out = r.sub;
  return true;
}

bool declarable_top_block(const std::string& w, Ctx& out) {
  for (const char* word : kDeclarableTop)
    if (w == word) return top_block_context(w, out);
  return false;
}

bool appearance_block_context(const std::string& w, Ctx& out) {
  Rule r;
  if (!look(kDeclarable, w, r)) return false;
  out = r.sub;
  return true;
}

bool is_spline_type(const std::string& w) {
  Rule r;
  return look(kSpline, w, r);
}

bool is_transform_keyword(const std::string& w) {
  Rule r;
  return look(kTransforms, w, r);
}

namespace {

// POV-Ray 3.7's reserved words; ours (the point-set keywords, ...) come from the tables.
bool is_povray_reserved(const std::string& word) {
  static const std::set<std::string> words = {
      "aa_level", "aa_threshold", "abs", "absorption", "accuracy", "acos", "acosh", "adaptive",
      "adc_bailout", "agate", "agate_turb", "all", "all_intersections", "alpha", "altitude",
      "always_sample", "ambient", "ambient_light", "angle", "aoi", "aperture", "arc_angle",
      "area_illumination", "area_light", "array", "asc", "ascii", "asin", "asinh",
      "assumed_gamma", "atan", "atan2", "atanh", "atmosphere", "autostop", "average",
      "b_spline", "background", "bezier_spline", "bicubic_patch", "bitwise_and", "bitwise_or",
      "bitwise_xor", "black_hole", "blob", "blur_samples", "bokeh", "bounded_by", "box",
      "boxed", "bozo", "brick", "brick_size", "brightness", "brilliance", "bump_map",
      "bump_size", "bumps", "camera", "caustics", "ceil", "cells", "charset", "checker", "chr",
      "circular", "clipped_by", "clock", "clock_delta", "clock_on", "collect", "color",
      "color_map", "colour", "colour_map", "component", "composite", "concat", "cone",
      "confidence", "conic_sweep", "conserve_energy", "contained_by", "control0", "control1",
      "coords", "cos", "cosh", "count", "crackle", "crand", "cube", "cubic", "cubic_spline",
      "cubic_wave", "cutaway_textures", "cylinder", "cylindrical", "datetime", "defined",
      "degrees", "density", "density_file", "density_map", "dents", "deprecated", "df3",
      "difference", "diffuse", "dimension_size", "dimensions", "direction", "disc",
      "dispersion", "dispersion_samples", "dist_exp", "distance", "distance_maximum", "div",
      "double_illuminate", "eccentricity", "emission", "error_bound", "evaluate", "exp",
      "expand_thresholds", "exponent", "exr", "exterior", "extinction", "face_indices",
      "facets", "fade_color", "fade_colour", "fade_distance", "fade_power", "falloff",
      "falloff_angle", "false", "file_exists", "final_clock", "final_frame", "finish",
      "fisheye", "flatness", "flip", "floor", "focal_point", "fog", "fog_alt", "fog_offset",
      "fog_type", "form", "frame_number", "frequency", "fresnel", "function", "gamma", "gather",
      "gif", "global_lights", "global_settings", "gradient", "granite", "gray_threshold",
      "h_angle", "hdr", "height_field", "hexagon", "hf_gray_16", "hierarchy", "hollow",
      "hypercomplex", "iff", "image_height", "image_map", "image_pattern", "image_width",
      "importance", "initial_clock", "initial_frame", "input_file_name", "inside",
      "inside_vector", "int", "interior", "interior_texture", "internal", "interpolate",
      "intersection", "intervals", "inverse", "ior", "irid", "irid_wavelength", "isosurface",
      "jitter", "jpeg", "julia", "julia_fractal", "lambda", "lathe", "leopard", "light_group",
      "light_source", "linear_spline", "linear_sweep", "ln", "load_file", "location", "log",
      "look_at", "looks_like", "low_error_factor", "magnet", "major_radius", "mandel",
      "map_type", "marble", "material", "material_map", "matrix", "max", "max_extent",
      "max_gradient", "max_intersections", "max_iteration", "max_sample", "max_trace",
      "max_trace_level", "maximum_reuse", "media", "media_attenuation", "media_interaction",
      "merge", "mesh", "mesh2", "mesh_camera", "metallic", "method", "metric", "min",
      "min_extent", "minimum_reuse", "mm_per_unit", "mod", "mortar", "natural_spline",
      "nearest_count", "no", "no_bump_scale", "no_image", "no_radiosity", "no_reflection",
      "no_shadow", "noise_generator", "normal", "normal_indices", "normal_map",
      "normal_vectors", "now", "number_of_waves", "object", "octaves", "off", "offset", "omega",
      "number_of_sides", "number_of_tiles",
      "omnimax", "on", "once", "onion", "open", "orient", "orientation", "orthographic", "ovus",
      "panoramic", "parallel", "parametric", "pass_through", "pattern", "pavement",
      "perspective", "pgm", "phase", "phong", "phong_size", "photons", "pi", "pigment",
      "pigment_map", "pigment_pattern", "planar", "plane", "png", "point_at", "poly",
      "poly_wave", "polygon", "polynomial", "pot", "pow", "ppm", "precision", "precompute",
      "premultiplied", "pretrace_end", "pretrace_start", "prism", "prod", "projected_through",
      "pwr", "quadratic_spline", "quadric", "quartic", "quaternion", "quick_color",
      "quick_colour", "quilted", "radial", "radians", "radiosity", "radius", "rainbow",
      "ramp_wave", "rand", "range_divider", "ratio", "reciprocal", "recursion_limit",
      "reflection", "reflection_exponent", "refraction", "repeat", "rgb", "rgbf", "rgbft",
      "rgbt", "right", "ripples", "rotate", "roughness", "samples", "save_file", "scale",
      "scallop_wave", "scattering", "seed", "select", "shadowless", "sin", "sine_wave", "sinh",
      "sint16be", "sint16le", "sint32be", "sint32le", "sint8", "size", "sky", "sky_sphere",
      "slice", "slope", "slope_map", "smooth", "smooth_triangle", "solid", "sor", "spacing",
      "specular", "sphere", "sphere_sweep", "spherical", "spiral1", "spiral2", "spline",
      "split_union", "spotlight", "spotted", "sqr", "sqrt", "square", "srgb", "srgbf", "srgbft",
      "srgbt", "str", "strcmp", "strength", "strlen", "strlwr", "strupr", "sturm", "substr",
      "subsurface", "sum", "superellipsoid", "sys", "tan", "tanh", "target", "text", "texture",
      "texture_list", "texture_map", "tga", "thickness", "threshold", "tiff", "tightness",
      "tile2", "tiles", "tiling", "tolerance", "toroidal", "torus", "trace", "transform",
      "translate", "triangle", "triangle_wave", "triangular", "true", "ttf", "turb_depth",
      "turbulence", "type", "u_steps", "uint16le", "uint8", "ultra_wide_angle", "union",
      "unit16be", "up", "use_alpha", "use_color", "use_colour", "use_index", "utf8",
      "uv_indices", "uv_mapping", "uv_vectors", "v_angle", "v_steps", "val", "variance",
      "vaxis_rotate", "vcross", "vdot", "version", "vertex_vectors", "vlength", "vnormalize",
      "vrotate", "vstr", "vturbulence", "warp", "water_level", "waves", "width", "wood",
      "wrinkles", "yes",
      "red", "green", "blue", "filter", "transmit", "x", "y", "z", "t", "u", "v"};
  return words.count(word) > 0;
}

}  // namespace

bool is_reserved(const std::string& word) { return is_povray_reserved(word) || is_supported_keyword(word); }

bool is_color_modifier(const std::string& w) {
  return w == "rgb" || w == "rgbf" || w == "rgbt" || w == "rgbft" || w == "red" || w == "green" ||
         w == "blue" || w == "filter" || w == "transmit";
}

bool is_color_keyword(const std::string& w) { return w == "color" || w == "colour" || is_color_modifier(w); }

bool is_expression_keyword(const std::string& w) {
  static const std::set<std::string> words = {
      "x", "y", "z", "t", "u", "v", "pi", "true", "false", "yes", "no", "on", "off", "version",
      "clock", "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh",
      "sqrt", "pow", "abs", "min", "max", "floor", "ceil", "int", "mod", "div", "exp", "log",
      "ln", "radians", "degrees", "vlength", "vnormalize", "vcross", "vdot", "vrotate", "select",
      "sqr", "str", "concat", "strlen", "chr", "val", "defined", "image_width", "image_height",
      // user functions (parser/function/) and the built-ins only their bodies know
      "function", "internal", "prod", "sum", "acosh", "asinh", "atanh",
      // parser/language/
      "clock_delta", "clock_on", "frame_number", "initial_frame", "final_frame", "initial_clock",
      "final_clock", "seed", "rand", "dimensions", "dimension_size", "strupr", "strlwr", "substr",
      "vstr", "asc", "strcmp", "file_exists", "vaxis_rotate", "bitwise_and", "bitwise_or",
      "bitwise_xor", "min_extent", "max_extent", "inside", "trace", "vturbulence"};
  return words.count(w) > 0 || is_color_keyword(w);
}

// Every word some table above (or the shape registry) defines, gathered once.
bool is_supported_keyword(const std::string& word) {
  static const std::set<std::string> words = [] {
    std::set<std::string> w;
    auto add = [&w](const auto& table) {
      for (const Entry& e : table) w.insert(e.word);
    };
    add(kObjects), add(kTopBlocks), add(kTransforms), add(kModifiers), add(kCamera), add(kLight);
    add(kGlobals), add(kTexture), add(kPigment), add(kFinish), add(kReflection), add(kInterior);
    add(kIrid), add(kImage), add(kSkySphere), add(kFog), add(kRainbow), add(kTransformBody);
    add(kBlob), w.insert("strength"), add(kHeightField);
    w.insert("gamma"), w.insert("premultiplied");
    for (const CameraType& t : all_camera_types()) w.insert(t.keyword);
    add(kDeclarable), add(kPatternModifiers), add(kNormal), add(kMaterial), add(kWarp), add(kDefault);
    add(kMesh), add(kMesh2), add(kSpline), add(kMeshCamera);
    w.insert("default");
    for (const PatternEntry& p : all_patterns()) {
      w.insert(p.keyword);
      for (const PatternParam& k : p.keywords) w.insert(k.name);
    }
    for (const ShapeEntry& s : all_shapes()) {
      w.insert(s.keyword);
      for (const KeywordArg& k : s.keywords) w.insert(k.word);
    }
    return w;
  }();
  return words.count(word) > 0 || is_expression_keyword(word);
}

}  // namespace pss
