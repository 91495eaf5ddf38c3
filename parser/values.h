// What the evaluator computes: values of expressions and declarations, and descriptions of
// objects. Descriptions are not render objects: `object { Name ... }` copies one, and the
// builder (builder.h) turns the final descriptions into a Scene.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/function/function.h"
#include "core/atmosphere/fog.h"
#include "core/atmosphere/sky_sphere.h"
#include "core/camera.h"
#include "core/light.h"
#include "core/object.h"
#include "core/texture/texture.h"
#include "core/transform.h"
#include "csg/combine.h"
#include "parser/shape_registry.h"
#include "parser/source.h"

namespace pss {

struct ObjectDesc;
struct MeshData;
struct ArrayValue;  // parser/language/array_value.h

enum class ValueKind { Float, Vector, Color, String, Object, Texture, Pigment, Finish, Interior, Macro,
                       Normal, Material, ColorMap, PigmentMap, NormalMap, SlopeMap, TextureMap,
                       Function, Camera, SkySphere, Fog, Array, Transform,
                       File,    // File: an #fopen handle, v[0] its number (parser/language/scene_files.h)
                       Spline };  // spline { } (parser/language/eval_spline.cpp)

// material { texture interior }: what it gives an object.
struct MaterialDesc {
  std::shared_ptr<const Texture> texture;           // null: none given
  std::shared_ptr<const Texture> interior_texture;  // null: none given
  std::shared_ptr<const Interior> interior;         // null: none given
};

// A declared map (#declare M = color_map { ... }): the entries of one of its kinds.
struct MapValue {
  BlendMap<Color> colors;
  BlendMap<std::shared_ptr<const Pigment>> pigments;
  BlendMap<std::shared_ptr<const Normal>> normals;
  BlendMap<Eigen::Vector2d> slopes;
  BlendMap<std::shared_ptr<const Texture>> textures;
};

struct Item;

// "a float", "a vector", ... for messages.
const char* kind_name(ValueKind k);

struct Value {
  ValueKind kind = ValueKind::Float;
  std::vector<double> v;  // Float: 1 value; Vector: 2 or more; Color: r g b filter transmit
  std::string s;
  std::shared_ptr<const ObjectDesc> object;
  std::shared_ptr<const Texture> texture;
  std::shared_ptr<const Pigment> pigment;
  std::shared_ptr<const Finish> finish;
  std::shared_ptr<const Interior> interior;
  const Item* macro = nullptr;  // Macro: its #macro item (the syntax trees outlive evaluation)
  std::shared_ptr<const Normal> normal;
  std::shared_ptr<const MaterialDesc> material;
  std::shared_ptr<const MapValue> map;  // ColorMap .. TextureMap
  std::shared_ptr<const Function> function;  // Function (parser/function/)
  std::shared_ptr<const Camera> camera;    // Camera (resolved: vectors final)
  std::shared_ptr<const SkySphere> sky;    // SkySphere
  std::shared_ptr<const Fog> fog;          // Fog
  // Array: shared only while a value is passed along; a variable holding it owns it alone
  // (an assignment copies a shared array, as POV-Ray copies arrays on #declare).
  std::shared_ptr<ArrayValue> array;
  std::shared_ptr<const Transform> transform;  // Transform
  std::shared_ptr<const Spline> spline;        // Spline

  static Value of(ValueKind k) {
    Value v;
    v.kind = k;
    return v;
  }
  static Value number(double f) {
    Value v = of(ValueKind::Float);
    v.v = {f};
    return v;
  }
  static Value vec(std::vector<double> c) {
    Value v = of(ValueKind::Vector);
    v.v = std::move(c);
    return v;
  }
  static Value color(const Color& c) {
    Value v = of(ValueKind::Color);
    v.v = {c.rgb[0], c.rgb[1], c.rgb[2], c.filter, c.transmit};
    return v;
  }
  static Value string(std::string s) {
    Value v = of(ValueKind::String);
    v.s = std::move(s);
    return v;
  }
};

// A primitive's evaluated arguments, in the types its registry entry declares.
struct ShapeValues {
  std::vector<Value> positional;
  std::vector<FileLoc> positional_locs;  // where each was written: errors about a file name point there
  std::map<std::string, double> numbers;  // keyword numbers (and named optional positionals)
  std::map<std::string, std::string> words;
  std::set<std::string> flags;
  std::map<std::string, std::vector<double>> lists;  // Floats3 keywords
  std::map<std::string, std::shared_ptr<const ObjectDesc>> objects;  // Object keywords
  // A shape the evaluator made itself (mesh, mesh2, polygon, blob,
  // height_field: their data is not positional).
  std::shared_ptr<const Shape> built;
  // mesh and mesh2: the data `built` was made of (mesh { Identifier } and mesh_camera read it).
  std::shared_ptr<const MeshData> mesh;
};

struct ObjectDesc {
  enum class Kind { Shape, Csg, Light };
  Kind kind = Kind::Shape;
  FileLoc loc;
  std::string keyword;  // sphere, union, light_source, ...

  const ShapeEntry* shape = nullptr;  // Shape
  std::shared_ptr<const ShapeValues> args;

  CsgOp op = CsgOp::Union;  // Csg
  bool difference = false;
  std::vector<std::shared_ptr<const ObjectDesc>> children;
  // light_group { } (a union whose lights light only its objects). A copy of a declared group
  // (object { G }, or G inside another group) also takes the enclosing groups' lights, where a
  // group written inside another does not (both measured on POV-Ray 3.7).
  bool light_group = false;
  bool global_lights = false;
  bool copied_group = false;

  Light light;  // Light, before xf
  std::shared_ptr<const ObjectDesc> projected_through;  // Light: projected_through { object }

  // Object to (parent) world. A texture is kept in the frame after xf: a transform applied
  // to the object after its texture was given moves the texture too.
  Transform xf;
  std::shared_ptr<const Texture> texture;    // null: none of its own
  std::shared_ptr<const Texture> interior_texture;  // inside surfaces; null: none of its own
  std::shared_ptr<const Interior> interior;  // null: none of its own
  // Per-surface textures (a mesh's triangles' own, a blob's components'), indexed by
  // Shape::texture_slot; kept in the frame after xf like `texture`. Null entries: none.
  std::vector<std::shared_ptr<const Texture>> surface_textures;
  bool no_shadow = false;
  bool hollow = false;
  bool inverse = false;
  // An object-level uv_mapping not yet used: the next texture, pigment or normal given is
  // uv-mapped (POV-Ray 3.7, measured: `uv_mapping pigment { }` = `pigment { uv_mapping }`).
  bool uv_mapping_next = false;
  FileLoc uv_mapping_loc;  // where it was written
  Visibility visibility;  // no_image, no_reflection, double_illuminate
  // clipped_by / bounded_by objects, each already carrying the inverse of xf as it was when the
  // modifier was read, so only the transforms written after it move them with the object.
  std::vector<std::shared_ptr<const ObjectDesc>> clipped_by, bounded_by;

  // What the evaluator's limits count: how deep CSG nests in it (1 for a primitive or a light),
  // and how many render objects the builder will make of it (itself and everything it holds,
  // a copy counted each time it is used).
  int depth = 1;
  long long parts = 1;
};

// Pigments and textures moved by an object's transform (pattern entries move with their
// parent; uv-mapped patterns stay on the surface).
std::shared_ptr<const Pigment> transformed(const std::shared_ptr<const Pigment>& p, const Transform& t);
std::shared_ptr<const Texture> transformed(const std::shared_ptr<const Texture>& tex, const Transform& t);

}  // namespace pss
