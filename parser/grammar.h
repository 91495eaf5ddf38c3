// Which words may appear where: the keyword tables the parser consults for each kind of body.
#pragma once

#include <string>

namespace pss {

enum class Ctx { Top, Shape, Csg, ObjectRef, Camera,
                 MeshCamera,  // mesh_camera { rays distribution [max_distance] mesh { } ... [smooth] }
                 Light, Background, Globals, SkySphere, Fog, Rainbow,
                 Texture, Pigment,
                 Finish, Reflection, Interior, Irid,
                 Normal, Material, Warp,
                 Map,      // color_map, pigment_map, normal_map, slope_map, texture_map: [ entries ]
                 Default,  // #default { texture | pigment | finish | normal }
                 Clip,     // clipped_by { objects | bounded_by }, bounded_by { objects | clipped_by }
                 Image,    // image_map, bump_map, image_pattern: [type] "file" [gamma g] mods
                 MacroExpr,  // a macro called inside an expression: its body yields a value
                 Transform,  // transform { transforms, transform identifiers, inverse }
                 Mesh,       // mesh { ["file"] triangle { } smooth_triangle { } inside_vector modifiers }
                 Mesh2,      // mesh2 { vertex_vectors { } ... face_indices { } inside_vector modifiers }
                 MeshList,   // vertex_vectors { N, v1, ... } and the other mesh2 lists; texture_list
                 Polygon,    // polygon { N, p1, ... modifiers }
                 Blob,           // blob { components threshold hierarchy sturm modifiers }
                 BlobComponent,  // blob's sphere { c, r, [strength] s mods } and cylinder { }
                 HeightField,  // height_field { [type] "file" | function W, H { } smooth ... }
                 Spline,       // spline { [Name] [type] t, <v> ... } (parser/language/eval_spline.cpp)
                 LightGroup,   // light_group { objects, lights, object identifiers, global_lights b }
                 Tiles,        // tiles { texture { } tile2 texture { } } (a texture's old checker)
                 ObjectPattern,  // pigment { object { Name | object  entry [,] entry } }
                 FileWrite };    // #write (F, values and directives giving values): up to ')'


// How a keyword's argument is written.
enum class Arg {
  None,         // open, shadowless
  Expr,         // translate <1,0,0>
  OptExpr,      // metallic [0.5]
  Exprs4,       // area_light <a1>, <a2>, n1, n2
  Word,         // normals estimate
  Block,        // pigment { ... }
  ExprOrBlock,  // reflection 0.5 | reflection { ... }
  AlbedoExprs,  // diffuse [albedo] a [, b] | phong [albedo] a (has_arg: albedo given)
  Exprs2,       // black_hole <c>, r   (two expressions, the comma optional)
  Exprs3,       // evaluate a, b, c
  ParenExprs2,  // pwr(x, y)
  ExprAxes,     // precompute 10 x, y, z  (an expression, then a list of x, y and z)
  OptExprs2,    // planar [<n>, d]     (none, one or two expressions)
  PaletteAmount,  // filter all a | filter index, a (image_map; has_arg: the index form)
  Pattern,      // a pattern of the registry (parser/texture/pattern_registry.h): its positional
                // parameters, then a list pattern's entries (colours | pigment/normal/texture
                // blocks, per the body), then in a normal the optional bump amount
};

struct Rule {
  Arg arg = Arg::None;
  Ctx sub = Ctx::Top;  // body context of Block / ExprOrBlock
};

// The rule for `word` inside a body of kind `ctx` (shape keywords come from the shape
// registry); false when the word is not a keyword of that body.
bool find_rule(Ctx ctx, const std::string& shape_keyword, const std::string& word, Rule& out);

// Object statements: primitives, CSG, object { }, light_source.
bool is_object_keyword(const std::string& word);
Ctx object_context(const std::string& word);
// camera, background, global_settings: their body's context.
bool top_block_context(const std::string& word, Ctx& out);
// camera, sky_sphere, fog: the top-level statements a #declare may hold.
bool declarable_top_block(const std::string& word, Ctx& out);
// texture, pigment, finish, interior, normal, material and the maps (color_map, ...): the
// blocks that may also stand alone in #declare and macro values.
bool appearance_block_context(const std::string& word, Ctx& out);
// Bodies that may hold a pattern (pigment, normal, texture).
bool holds_pattern(Ctx c);
bool is_transform_keyword(const std::string& word);  // translate rotate scale matrix
bool is_spline_type(const std::string& word);  // linear_spline quadratic_spline cubic_spline natural_spline

// Any POV-Ray 3.7 reserved word (supported or not) or word of our grammar's tables, so an
// unsupported feature is reported as such instead of as an unknown identifier.
bool is_reserved(const std::string& word);
// Words that begin an expression: functions, constants, colour keywords.
bool is_expression_keyword(const std::string& word);
bool is_color_keyword(const std::string& word);
bool is_color_modifier(const std::string& word);  // rgb.. red.. filter transmit
// A keyword this implementation supports somewhere (used to tell "not allowed here" from
// "not supported at all"): the words of the grammar's tables and the shape registry.
bool is_supported_keyword(const std::string& word);

}  // namespace pss
