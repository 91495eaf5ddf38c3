// The evaluator walks the syntax tree with a symbol table (#declare global, #local scoped per
// include file), runs the directives, and produces descriptions (values.h) of the scene.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <tuple>
#include <memory>
#include <set>
#include <optional>
#include <string>
#include <vector>

#include "core/camera.h"
#include "core/shapes/implicit/blob.h"
#include "core/scene.h"
#include "parser/ast.h"
#include "parser/file_access.h"
#include "parser/grammar.h"
#include "parser/load_scene.h"
#include "parser/language/array_value.h"
#include "parser/language/scene_files.h"
#include "parser/values.h"

namespace pss {

// str()'s text of a number (width: negative pads with zeros; precision: negative is 6).
std::string povray_number_text(double v, int width, int prec);

// The evaluated scene, before the builder makes render objects of it.
struct SceneDesc {
  Camera camera;
  Color background;
  std::shared_ptr<const SkySphere> sky;  // null: none
  std::vector<Fog> fogs;
  std::vector<Rainbow> rainbows;
  GlobalSettings globals;
  std::vector<std::shared_ptr<const ObjectDesc>> objects;  // lights included (kind Light)
  std::vector<std::string> warnings;
};

class PatternBuild;
struct QueriedObject;  // language/eval_object_queries.cpp

// What an image block is for (Evaluator::eval_image): the keywords it takes and its gamma.
enum class ImageUse { ImageMap, BumpMap, ImagePattern, MaterialMap };

class Evaluator {
 public:
  explicit Evaluator(const ParseOptions& options) : options_(options) {}

  // Evaluates a main file whose text is given; returns the description.
  SceneDesc run(const std::string& text, const std::string& file_name);
  int default_noise_generator() const { return noise_generator_; }
  int number_of_waves() const { return number_of_waves_; }

  // Finds a data or include file where the scene may read (parser/file_access.h); `what`
  // names it in the error ("include file").
  FileLookup find_file(const std::string& name, const std::string& from_dir, const std::string& what) const {
    return access_.find(name, from_dir, what);
  }
  void warn(const FileLoc& loc, const std::string& message);

  // ---- expressions (eval_expr.cpp)
  Value eval(const Expr& e);
  double eval_float(const Expr& e);
  Vec3 eval_vec3(const Expr& e);  // a float is promoted (scale 2)
  Value eval_coefficients(const Expr& e);  // a vector of any length (poly's <A1, ... An>)
  Value eval_shape_value(const Expr& e);   // a number or vector of a shape's Values list
  Color eval_color(const Expr& e);
  std::string eval_string(const Expr& e);
  Color to_color(const Value& v, const FileLoc& loc);
  Vec3 to_vec3(const Value& v, const FileLoc& loc);
  double to_float(const Value& v, const FileLoc& loc);

  // A value used where a finite number is needed (1/0 alone is fine, as in POV-Ray):
  // "<what> must be finite" at loc otherwise. Returns the value.
  static double require_finite(double v, const FileLoc& loc, const std::string& what);
  static Vec3 require_finite(const Vec3& v, const FileLoc& loc, const std::string& what);
  static RGB require_finite(const RGB& v, const FileLoc& loc, const std::string& what);

 private:
  friend class PatternBuild;  // walks warp { } bodies
  friend class FunctionCompiler;  // parser/function/: looks names up, evaluates pattern and pigment bodies
  friend class MeshEvaluation;  // parser/shapes/eval_mesh.cpp: mesh, mesh2, polygon
  // Where functions run while parsing (calls in scene expressions, constant folding).
  ThreadContext function_ctx_;
  using ItemFn = std::function<void(const Item&)>;

  // What #default sets (POV-Ray's Default_Texture): every texture, pigment, normal and
  // finish starts from it, and a top-level object left without a texture gets it.
  std::shared_ptr<const Texture> default_texture_ = plain_black_texture();
  // global_settings { noise_generator }: the generator of the patterns written after it that
  // name none (POV-Ray 3.7's default is 2).
  int noise_generator_ = 2;
  // global_settings { number_of_waves }: the wave centres of the ripples and waves patterns
  // written after it (POV-Ray's default 10).
  int number_of_waves_ = 10;
  static std::shared_ptr<const Texture> plain_black_texture();

  const ParseOptions& options_;
  FileAccess access_;  // set by run(), from the main file's folder
  std::vector<std::unique_ptr<SourceFile>> sources_;
  // Parsed include files by path, kept alive (macros point into them) and parsed once.
  std::map<std::string, std::unique_ptr<const std::vector<Item>>> include_trees_;
  // [0] global; one more per include file and macro call. A variable is a slot of its own: a
  // macro parameter given an identifier (or an array element) shares the caller's slot, as
  // POV-Ray passes identifiers by reference.
  using Slot = std::shared_ptr<Value>;
  std::vector<std::map<std::string, Slot>> scopes_;
  std::vector<std::string> dirs_;                     // folder of each open file
  SceneDesc desc_;
  std::set<std::string> warned_;  // every warning text given so far
  double version_ = 3.7;  // what `version` reads before any #version
  bool version_set_ = false;
  FileLoc version_loc_;
  bool items_before_version_ = false;
  bool assumed_gamma_given_ = false;
  // Macro bodies parsed per calling context: (macro, context, shape keyword) -> items.
  std::map<std::tuple<const Item*, int, std::string>, std::vector<Item>> macro_trees_;
  int macro_depth_ = 0;
  // The parser bounds one tree's nesting; macro calls and includes stack trees, so the walk
  // keeps its own bound (errors instead of stack overflow) across all of them.
  int eval_depth_ = 0;
  // Loop iterations and macro calls of the whole scene: nested loops would otherwise multiply
  // their per-loop limits.
  long long work_ = 0;
  long long objects_ = 0;  // render objects of the top-level statements so far (max_objects)
  void count_work(const FileLoc& loc);
  struct EvalDepthGuard {
    Evaluator& ev;
    EvalDepthGuard(Evaluator& e, const FileLoc& loc);
    ~EvalDepthGuard() { --ev.eval_depth_; }
    EvalDepthGuard(const EvalDepthGuard&) = delete;
    EvalDepthGuard& operator=(const EvalDepthGuard&) = delete;
  };

  // ---- items (evaluator.cpp)
  void walk(const std::vector<Item>& items, const ItemFn& fn);
  void directive(const Item& it, const ItemFn& fn);
  void while_loop(const Item& it, const ItemFn& fn);
  void for_loop(const Item& it, const ItemFn& fn);
  void version(const Item& it);
  void switch_cases(const Item& it, const ItemFn& fn);
  void include(const Item& it, const ItemFn& fn);
  const std::vector<Item>& included_tree(const std::string& path, const FileLoc& loc);
  // Runs a macro's body in a new scope binding its parameters, in context ctx.
  void call_macro(const Item& macro, const FileLoc& loc, const std::vector<ExprPtr>& args, Ctx ctx,
                  const std::string& shape, const ItemFn& fn);
  Value macro_value(const Expr& call, const Item& macro);
  static SceneError with_context(const SceneError& e, const std::string& what, const FileLoc& at);
  void top_item(const Item& it);
  void finish_versions(const FileLoc& main_start);
  const Value* lookup(const std::string& name) const;
  Slot* find_slot(const std::string& name);  // the innermost variable of that name, or null
  // #declare changes the innermost variable of the name (a macro's local too, measured) and
  // makes a global one when there is none; #local makes or changes one in the current scope.
  void assign(const Item& declare, Value v);
  void store(Slot& slot, Value v, const FileLoc& loc);  // an array shared with another variable is copied first
  // Array elements made and copied by the whole scene: a loop making big arrays would
  // otherwise run for hours inside its iteration limit.
  long long array_work_ = 0;
  void count_array_work(const FileLoc& loc, long long elements);
  // A macro argument: the caller's slot for an identifier or array element, else a new one.
  Slot argument_slot(const Expr& arg, const Item& macro);
  std::vector<Slot> argument_slots(const Item& macro, const FileLoc& loc, const std::vector<ExprPtr>& args);
  // ---- arrays (language/eval_array.cpp)
  Value eval_array(const Expr& e);
  void fill_array(const Expr& list, ArrayValue& a, size_t dim, size_t& next);
  void put_element(ArrayValue& a, size_t index, Value v, const FileLoc& loc);
  // The slot `root[s0][s1]...` names (the subscripts checked); root_name for messages.
  Slot& element_slot(ArrayValue& a, const std::vector<const Expr*>& subs, const std::vector<double>& values,
                     const std::string& root_name, const FileLoc& loc);
  std::vector<double> subscript_values(const std::vector<const Expr*>& subs);
  // An Index expression's slot: the array from its root (a variable, not copied), then subscripts.
  Slot& indexed_slot(const Expr& e, Value& holder);
  Value eval_index(const Expr& e);
  void declare_element(const Item& it, Value v);
  bool element_defined(const std::string& name, const std::vector<ExprPtr>& subs, const FileLoc& loc);
  std::optional<Value> array_call(const Expr& e);  // dimensions, dimension_size
  // ---- more built-ins (language/eval_builtins.cpp)
  std::optional<Value> language_constant(const std::string& name);  // clock, frame_number, ...
  std::optional<Value> language_call(const Expr& e);  // seed, rand, strupr, vstr, bitwise_and, ...
  std::optional<Value> language_string_call(const Expr& e);
  Value vstr_call(const Expr& e);
  // min_extent, max_extent, inside, trace (language/eval_object_queries.cpp)
  std::optional<Value> object_query_call(const Expr& e);
  Value trace_call(const Expr& e);
  const struct QueriedObject& queried_object(const Expr& arg, const std::string& fn);
  std::map<const ObjectDesc*, std::shared_ptr<QueriedObject>> queried_;  // shared: the type is incomplete here
  // seed(N) streams: POV-Ray's generator, state per stream (language/random.h)
  std::vector<uint32_t> random_streams_;
  // #fopen #fclose #read #write, #debug (language/eval_file_io.cpp)
  SceneFiles files_;
  void file_io(const Item& it);
  void file_open(const Item& it);
  void file_close(const std::string& handle_name, int handle, const FileLoc& loc);
  void file_read(const Item& it, int handle);
  Value read_literal(SceneFile& f);
  void store_read_value(const Expr& target, Value v);
  void file_write(const Item& it, int handle);
  void close_files_at_end(const FileLoc& loc);
  void debug_message(const std::string& text);
  Value eval_call(const Expr& e);
  std::optional<Value> math_call(const Expr& e);  // nullopt: not one of these functions
  std::optional<Value> vector_call(const Expr& e);
  std::optional<Value> string_call(const Expr& e);
  Value eval_binary(const Expr& e);
  Value binary_op(const Expr& e, const Value& a, const Value& b);
  Value eval_builtin(const Expr& e, bool& found);
  Value eval_color_expr(const Expr& e);
  Value eval_declared_block(const Block& b);
  Value value_of_items(const std::vector<Item>& items, const FileLoc& loc, const std::string& owner,
                       const std::string& none);
  // spline { } and calls S(t [, type]) (language/eval_spline.cpp)
  std::shared_ptr<const Spline> eval_spline(const Block& b);
  Value spline_call(const Expr& e, const Spline& s);

  // ---- objects (eval_object.cpp)
  std::shared_ptr<ObjectDesc> eval_object(const Block& b);
  void eval_shape(const Block& b, const ShapeEntry& entry, ObjectDesc& d);
  void eval_object_ref(const Block& b, ObjectDesc& d);
  void warn_patch_in_intersection(const ObjectDesc& d);  // a parametric in an intersection or difference
  // parser/shapes/shape_keywords.cpp: a `function { }` argument, and the Object and Floats3
  // keywords of a shape (false: not one of those).
  Value eval_function_arg(const Expr& e, const std::string& shape, size_t index);
  bool shape_keyword_value(const Item& it, const ShapeEntry& entry, ShapeValues& args);
  // parser/shapes/eval_blob.cpp
  void eval_blob(const Block& b, ObjectDesc& d);
  BlobComponent eval_blob_component(const Block& b, std::shared_ptr<const Texture>* texture);
  // parser/shapes/eval_height_field.cpp
  void eval_height_field(const Block& b, ObjectDesc& d);
  std::vector<double> height_field_image(const Block& b, int& columns, int& rows);
  std::vector<double> height_field_function(const Block& b, int& columns, int& rows);
  void add_child(ObjectDesc& parent, std::shared_ptr<const ObjectDesc> child, const FileLoc& loc);
  void object_modifier(ObjectDesc& d, const Item& it, const std::string& owner);
  void apply_transform(ObjectDesc& d, const Transform& t);
  void clip_or_bound(ObjectDesc& d, const Item& it);
  void add_texture_layer(ObjectDesc& d, std::shared_ptr<const Texture> t);
  Transform eval_transform(const Item& it);
  Transform eval_transform_block(const Block& b);  // transform { ... [inverse] }
  Transform to_transform(const Value& v, const FileLoc& loc);
  // ---- lights (eval_light.cpp)
  std::shared_ptr<ObjectDesc> eval_light(const Block& b);
  void light_item(ObjectDesc& d, const Item& it);
  void area_light_item(Light& l, const Item& it);
  void eval_light_group(const Block& b, ObjectDesc& d);  // eval_light_group.cpp

  // ---- appearance (eval_texture.cpp, eval_pigment.cpp, eval_normal.cpp, eval_maps.cpp)
  // A null start means the #default one.
  std::shared_ptr<const Texture> eval_texture(const Block& b, std::shared_ptr<const Texture> start);
  // texture { A } texture { B } ...: the layers, bottom first (one texture stays itself).
  std::shared_ptr<const Texture> eval_layers(const std::vector<const Block*>& blocks);
  std::shared_ptr<const Pigment> eval_pigment(const Block& b, std::shared_ptr<const Pigment> start);
  std::shared_ptr<const Normal> eval_normal(const Block& b, std::shared_ptr<const Normal> start);
  std::shared_ptr<const MaterialDesc> eval_material(const Block& b);
  MapValue eval_map(const Block& b);
  void eval_map_entry(const Item& entry, const std::string& map, MapValue& out);
  void eval_body_entry(const Item& entry, const std::string& map, MapValue& out);
  Value declared_value(const Item& declare);
  void eval_default(const Block& b);
  // The object's top texture layer, editable by pigment/normal/finish (a new layer from the
  // default when the top is not a plain texture).
  std::shared_ptr<Texture> editable_top(ObjectDesc& d);
  std::shared_ptr<const Finish> eval_finish(const Block& b, const Finish& start);
  std::shared_ptr<const Interior> eval_interior(const Block& b, const Interior& start);
  // image_map, bump_map, image_pattern { } (eval_image.cpp): the file found and read (once per
  // scene), its gamma decided, the body's modifiers; bump_size goes to *bump_size.
  std::shared_ptr<const ImageMap> eval_image(const Block& b, ImageUse use, double* bump_size = nullptr);
  ImageFileData function_image(const Block& b);  // function W, H { F } in an image block
  // object { Name | object  entry [,] entry } in a pigment, normal or texture
  // (eval_object_pattern.cpp): the pattern; its entry items (at most two, outside first) into
  // `entries` for the caller, which reads them as its own kind.
  std::shared_ptr<const PatternFunction> eval_object_pattern(const Item& it, const std::string& entry_word,
                                                             std::vector<const Item*>& entries);
  // texture { material_map { } } (eval_texture.cpp): the image pattern into pb, the textures.
  std::vector<std::shared_ptr<const Texture>> eval_material_map(const Block& b, PatternBuild& pb);
  std::vector<std::shared_ptr<const Texture>> eval_tiles(const Block& b);  // tiles { A tile2 B }
  std::map<std::string, std::shared_ptr<const ImageFileData>> image_files_;  // by resolved path
  void eval_reflection(const Block& b, Finish& f);  // eval_finish.cpp
  void eval_irid(const Block& b, Finish& f);
  RGB eval_rgb_or_float(const Expr& e);

  // ---- camera, background, global settings (eval_view.cpp)
  Camera eval_camera(const Block& b);
  // The camera's items in POV-Ray's fixed order (eval_view.cpp).
  struct CameraItems;
  void resolve_camera(Camera& c, const CameraItems& items);
  void eval_focal_blur_item(Camera& c, const Item& it);
  // mesh_camera { } (eval_mesh_camera.cpp)
  std::shared_ptr<const MeshCamera> eval_mesh_camera(const Block& b);
  void check_mesh_camera(const Camera& c, const CameraItems& items, const FileLoc& at);
  Color eval_background(const Block& b);
  // ---- atmosphere (eval_atmosphere.cpp)
  std::shared_ptr<const SkySphere> eval_sky_sphere(const Block& b);
  Fog eval_fog(const Block& b);
  void fog_item(Fog& f, const Item& it);
  Rainbow eval_rainbow(const Block& b);
  void eval_globals(const Block& b);

  [[noreturn]] void not_allowed(const Item& it, const std::string& owner);
};

}  // namespace pss
