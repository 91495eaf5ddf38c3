#include "parser/shapes/eval_mesh.h"

#include <cmath>
#include <map>
#include <sstream>

#include "core/shapes/mesh/mesh_file.h"
#include "core/shapes/mesh/mesh_shape.h"
#include "parser/evaluator.h"

namespace pss {

namespace {

// Registry-like entries (keyword, bounded_by) for the ObjectDesc; the shape itself is built
// by the evaluator, so there is no factory.
const ShapeEntry kMeshEntry{"mesh", {}, {}, nullptr, true};
const ShapeEntry kMesh2Entry{"mesh2", {}, {}, nullptr, true};
const ShapeEntry kPolygonEntry{"polygon", {}, {}, nullptr, true};

// A count as written: whole numbers without decimals (1e12 as 1000000000000).
std::string count_text(double n) {
  if (std::isfinite(n) && std::abs(n) < 9e18 && n == std::floor(n)) return std::to_string(static_cast<long long>(n));
  std::ostringstream s;
  s << n;
  return s.str();
}

// mesh2's list blocks (their keywords in parser/grammar.cpp's kMesh2).
bool is_mesh2_list(const std::string& w) {
  return w == "vertex_vectors" || w == "normal_vectors" || w == "uv_vectors" || w == "texture_list" ||
         w == "face_indices" || w == "normal_indices" || w == "uv_indices";
}

}  // namespace

class MeshEvaluation {
 public:
  MeshEvaluation(Evaluator& ev, const Block& b, ObjectDesc& d) : ev_(ev), b_(b), d_(d) {}

  void mesh();
  void mesh2();
  void polygon();

 private:
  Evaluator& ev_;
  const Block& b_;
  ObjectDesc& d_;
  std::shared_ptr<MeshData> data_ = std::make_shared<MeshData>();
  std::optional<Vec3> inside_vector_;
  std::map<const Texture*, int> slots_;  // a texture used by several triangles: one slot

  int texture_slot(std::shared_ptr<const Texture> t);
  void mesh_triangle(const Item& it);
  void mesh_file(const Expr& name);
  bool mesh_keyword(const Item& it);
  bool copy_declared_mesh(const Expr& e);
  // A list block's values after its count, which must match.
  std::vector<Value> list_values(const Block& list, size_t& count);
  void face_list(const Block& list, std::vector<std::array<int, 3>>& faces, std::vector<int>* face_textures);
  std::vector<std::shared_ptr<const Texture>> texture_list_;
  int to_index(const Value& v, const FileLoc& loc, const char* what);
  void finish(const char* keyword);
};

int MeshEvaluation::texture_slot(std::shared_ptr<const Texture> t) {
  const auto [it, added] = slots_.emplace(t.get(), int(d_.surface_textures.size()));
  if (added) d_.surface_textures.push_back(std::move(t));
  return it->second;
}

// inside_vector <v> | hierarchy [on/off] (accepted: the mesh BVH is always built)
bool MeshEvaluation::mesh_keyword(const Item& it) {
  if (it.kind != ItemKind::Keyword) return false;
  if (it.word == "inside_vector") {
    inside_vector_ = Evaluator::require_finite(ev_.eval_vec3(*it.args[0]), it.args[0]->loc, "'inside_vector'");
    if (!(inside_vector_->squaredNorm() > 0)) throw_error(it.args[0]->loc, "'inside_vector' must not be zero");
    return true;
  }
  return it.word == "hierarchy";
}

// triangle { <a>, <b>, <c> [texture { }] } | smooth_triangle { <a>, <na>, ... [texture { }] }
void MeshEvaluation::mesh_triangle(const Item& it) {
  if (it.word != "triangle" && it.word != "smooth_triangle")
    throw_error(it.loc, "'mesh' holds only triangle and smooth_triangle, found '" + it.word + "'");
  const Block& t = *it.block;
  const bool smooth = it.word == "smooth_triangle";
  MeshTriangle tri;
  for (int k = 0; k < 3; ++k) {
    const Expr& p = *t.positional[size_t(smooth ? 2 * k : k)];
    tri.v[size_t(k)] = int(data_->vertices.size());
    data_->vertices.push_back(Evaluator::require_finite(ev_.eval_vec3(p), p.loc, "a triangle's vertex"));
    if (!smooth) continue;
    const Expr& n = *t.positional[size_t(2 * k + 1)];
    tri.n[size_t(k)] = int(data_->normals.size());
    data_->normals.push_back(Evaluator::require_finite(ev_.eval_vec3(n), n.loc, "a triangle's normal"));
  }
  ev_.walk(t.items, [&](const Item& sub) {
    if (sub.kind != ItemKind::Block || sub.word != "texture")
      throw_error(sub.loc, "a triangle in a mesh takes only 'texture', found '" + sub.word + "'");
    // texture { Identifier } (what POV-Ray allows here): the declared texture itself, so the
    // triangles that name it share one slot.
    const std::vector<Item>& body = sub.block->items;
    if (body.size() == 1 && body[0].kind == ItemKind::Expr && body[0].args[0]->kind == ExprKind::Ident)
      if (const Value v = ev_.eval(*body[0].args[0]); v.kind == ValueKind::Texture) return void(tri.texture = texture_slot(v.texture));
    tri.texture = texture_slot(ev_.eval_texture(*sub.block, nullptr));
  });
  if (static_cast<long long>(data_->triangles.size()) >= kMaxMeshElements)
    throw_error(it.loc, "'mesh' holds more than " + std::to_string(kMaxMeshElements) + " triangles");
  data_->triangles.push_back(tri);
}

// mesh { "file" }: found like an include file; its format by its extension (mesh_file.h).
void MeshEvaluation::mesh_file(const Expr& name_expr) {
  const std::string name = ev_.eval_string(name_expr);
  const FileLookup found = ev_.find_file(name, ev_.dirs_.back(), "mesh file");
  if (found.path.empty()) throw_error(name_expr.loc, found.error);
  try {
    data_ = read_mesh_file(found.path);
  } catch (const ShapeError& e) {
    throw_error(name_expr.loc, std::string("mesh: ") + e.what());
  }
}

// mesh { Identifier modifiers }: a copy of a declared mesh (POV-Ray takes any object's
// identifier in its own keyword's braces), then modified; false when the name is no object
// (a string variable: a file name).
bool MeshEvaluation::copy_declared_mesh(const Expr& e) {
  if (e.kind != ExprKind::Ident) return false;
  const Value v = ev_.eval(e);
  if (v.kind != ValueKind::Object) return false;
  if (!v.object->args || !v.object->args->mesh)
    throw_error(e.loc, "'mesh { Identifier }' needs a declared mesh or mesh2, found a " + v.object->keyword);
  d_ = *v.object;
  ev_.walk(b_.items, [&](const Item& it) {
    if (it.kind == ItemKind::Block && is_object_keyword(it.word))
      throw_error(it.loc, "a copy of a declared mesh takes no '" + it.word + "'");
    if (!mesh_keyword(it)) ev_.object_modifier(d_, it, "mesh");
  });
  if (inside_vector_) {  // a new inside_vector makes a new shape over the same data
    auto values = std::make_shared<ShapeValues>(*d_.args);
    try {
      values->built = make_mesh(values->mesh, inside_vector_, "mesh");
    } catch (const ShapeError& err) {
      throw_error(b_.loc, err.what());
    }
    d_.args = values;
  }
  return true;
}

void MeshEvaluation::mesh() {
  d_.shape = &kMeshEntry;
  if (!b_.positional.empty() && copy_declared_mesh(*b_.positional[0])) return;
  if (!b_.positional.empty()) mesh_file(*b_.positional[0]);
  ev_.walk(b_.items, [&](const Item& it) {
    if (it.kind == ItemKind::Block && is_object_keyword(it.word)) {
      if (!b_.positional.empty()) throw_error(it.loc, "a mesh read from a file holds no triangles");
      return mesh_triangle(it);
    }
    if (!mesh_keyword(it)) ev_.object_modifier(d_, it, "mesh");
  });
  finish("mesh");
}

// list { N, entries }: the entries (textures go to texture_list_), their number checked
// against N before anything is sized by it.
std::vector<Value> MeshEvaluation::list_values(const Block& list, size_t& count) {
  std::vector<Value> out;
  bool have_count = false;
  size_t textures = 0;
  ev_.walk(list.items, [&](const Item& it) {
    if (it.kind == ItemKind::Block) {  // texture { } in texture_list
      if (list.word != "texture_list" || !have_count)
        throw_error(it.loc, "'" + list.word + "' holds " + (have_count ? "values" : "its count first") + ", found '" + it.word + "'");
      texture_list_.push_back(ev_.eval_texture(*it.block, nullptr));
      ++textures;
      return;
    }
    if (it.kind != ItemKind::Expr) throw_error(it.loc, "unexpected '" + it.word + "' in '" + list.word + "'");
    Value v = ev_.eval(*it.args[0]);
    if (!have_count) {
      const double n = ev_.to_float(v, it.args[0]->loc);
      if (!(n >= 0 && n <= double(kMaxMeshElements) && n == std::floor(n)))
        throw_error(it.args[0]->loc, "'" + list.word + "' count must be a whole number from 0 to " +
                                         std::to_string(kMaxMeshElements) + ", got " + count_text(n));
      count = size_t(n);
      have_count = true;
      return;
    }
    if (list.word == "texture_list") throw_error(it.loc, "'texture_list' holds textures");
    out.push_back(std::move(v));
  });
  if (!have_count) throw_error(list.loc, "'" + list.word + "' needs its count first");
  const size_t found = list.word == "texture_list" ? textures : out.size();
  if (list.word != "face_indices" && found != count)
    throw_error(list.loc, "'" + list.word + "' declares " + std::to_string(count) + " entries, found " + std::to_string(found));
  return out;
}

int MeshEvaluation::to_index(const Value& v, const FileLoc& loc, const char* what) {
  const double x = ev_.to_float(v, loc);
  if (!(x >= 0 && x < 2147483647.0)) throw_error(loc, std::string("'") + what + "': index " + count_text(x) + " is negative or too large");
  return int(x);
}

// face_indices / normal_indices / uv_indices { N, <a, b, c> [, t | , t1, t2, t3] ... }
void MeshEvaluation::face_list(const Block& list, std::vector<std::array<int, 3>>& faces, std::vector<int>* face_textures) {
  size_t count = 0;
  const std::vector<Value> values = list_values(list, count);
  const char* what = list.word.c_str();
  size_t extra = 0;  // texture indices after the current face
  for (const Value& v : values) {
    if (v.kind == ValueKind::Vector) {
      if (v.v.size() != 3) throw_error(list.loc, "'" + list.word + "': a face needs 3 indices, got " + std::to_string(v.v.size()));
      faces.push_back({to_index(Value::number(v.v[0]), list.loc, what), to_index(Value::number(v.v[1]), list.loc, what),
                       to_index(Value::number(v.v[2]), list.loc, what)});
      if (face_textures) face_textures->push_back(-1);
      extra = 0;
      continue;
    }
    if (!face_textures || faces.empty() || ++extra > 3)
      throw_error(list.loc, "'" + list.word + "': expected a vector <a, b, c>, found " + kind_name(v.kind));
    if (extra == 1) face_textures->back() = to_index(v, list.loc, what);
    else if (extra == 2) ev_.warn(list.loc, "face_indices: three texture indices per face: the first is used (textures are not blended across a triangle)");
  }
  if (faces.size() != count)
    throw_error(list.loc, "'" + list.word + "' declares " + std::to_string(count) + " faces, found " + std::to_string(faces.size()));
}

void MeshEvaluation::mesh2() {
  d_.shape = &kMesh2Entry;
  std::vector<std::array<int, 3>> faces, normal_faces, uv_faces;
  std::vector<int> face_textures;
  bool have_normal_faces = false, have_uv_faces = false;
  ev_.walk(b_.items, [&](const Item& it) {
    if (mesh_keyword(it)) return;
    if (it.kind != ItemKind::Block || !is_mesh2_list(it.word)) return ev_.object_modifier(d_, it, "mesh2");
    const Block& list = *it.block;
    size_t count = 0;
    if (it.word == "face_indices") return face_list(list, faces, &face_textures);
    if (it.word == "normal_indices") return face_list(list, normal_faces, nullptr), void(have_normal_faces = true);
    if (it.word == "uv_indices") return face_list(list, uv_faces, nullptr), void(have_uv_faces = true);
    const std::vector<Value> values = list_values(list, count);
    for (const Value& v : values) {
      const FileLoc& loc = list.loc;
      if (it.word == "uv_vectors") {
        if (v.kind != ValueKind::Vector || v.v.size() < 2) throw_error(loc, "'uv_vectors' holds 2-D vectors, found " + std::string(kind_name(v.kind)));
        data_->uvs.emplace_back(Evaluator::require_finite(v.v[0], loc, "a uv vector"), Evaluator::require_finite(v.v[1], loc, "a uv vector"));
      } else {
        const Vec3 p = Evaluator::require_finite(ev_.to_vec3(v, loc), loc, "'" + it.word + "' entry");
        (it.word == "vertex_vectors" ? data_->vertices : data_->normals).push_back(p);
      }
    }
  });
  if (faces.empty()) throw_error(b_.loc, "'mesh2' needs face_indices");
  if (have_normal_faces && normal_faces.size() != faces.size())
    throw_error(b_.loc, "'mesh2': normal_indices has " + std::to_string(normal_faces.size()) + " faces, face_indices " + std::to_string(faces.size()));
  if (have_uv_faces && uv_faces.size() != faces.size())
    throw_error(b_.loc, "'mesh2': uv_indices has " + std::to_string(uv_faces.size()) + " faces, face_indices " + std::to_string(faces.size()));
  for (const auto& t : texture_list_) texture_slot(t);
  data_->triangles.reserve(faces.size());
  for (size_t i = 0; i < faces.size(); ++i) {
    MeshTriangle t;
    t.v = faces[i];
    // Without normal_indices (uv_indices), the face indices index the normals (uvs) too.
    if (!data_->normals.empty()) t.n = have_normal_faces ? normal_faces[i] : faces[i];
    if (!data_->uvs.empty()) t.uv = have_uv_faces ? uv_faces[i] : faces[i];
    if (face_textures[i] >= int(texture_list_.size()))
      throw_error(b_.loc, "'mesh2': face " + std::to_string(i) + ": texture index " + std::to_string(face_textures[i]) +
                              " out of range (" + std::to_string(texture_list_.size()) + " textures)");
    t.texture = face_textures[i];
    data_->triangles.push_back(t);
  }
  finish("mesh2");
}

// polygon { N, <p1>, ... <pN> modifiers }: 2-D points have z = 0.
void MeshEvaluation::polygon() {
  d_.shape = &kPolygonEntry;
  bool have_count = false;
  double count = 0;
  std::vector<Vec3> points;
  ev_.walk(b_.items, [&](const Item& it) {
    if (it.kind != ItemKind::Expr) return ev_.object_modifier(d_, it, "polygon");
    const Value v = ev_.eval(*it.args[0]);
    if (!have_count) {
      count = ev_.to_float(v, it.args[0]->loc);
      if (!(count >= 3 && count <= double(kMaxMeshElements)))
        throw_error(it.args[0]->loc, "'polygon' needs a point count from 3 to " + std::to_string(kMaxMeshElements) + ", got " + count_text(count));
      have_count = true;
      return;
    }
    if (v.kind != ValueKind::Vector && v.kind != ValueKind::Float)
      throw_error(it.args[0]->loc, std::string("'polygon' holds points, found ") + kind_name(v.kind));
    Vec3 p = Vec3::Zero();
    for (size_t k = 0; k < 3 && k < v.v.size(); ++k) p[int(k)] = v.v[k];
    if (v.kind == ValueKind::Float) p = Vec3::Constant(v.v[0]);
    points.push_back(Evaluator::require_finite(p, it.args[0]->loc, "a polygon point"));
  });
  if (!have_count) throw_error(b_.loc, "'polygon' needs its point count first");
  if (double(points.size()) != count)
    throw_error(b_.loc, "'polygon' declares " + count_text(count) + " points, found " + std::to_string(points.size()));
  auto values = std::make_shared<ShapeValues>();
  try {
    values->built = make_polygon(points);
  } catch (const ShapeError& e) {
    throw_error(b_.loc, e.what());
  }
  d_.args = values;
}

void MeshEvaluation::finish(const char* keyword) {
  auto values = std::make_shared<ShapeValues>();
  try {
    values->built = make_mesh(data_, inside_vector_, keyword);
  } catch (const ShapeError& e) {
    throw_error(b_.loc, e.what());
  }
  values->mesh = data_;
  d_.args = values;
}

}  // namespace pss

namespace pss {

bool is_mesh_keyword(const std::string& w) { return w == "mesh" || w == "mesh2" || w == "polygon"; }

void eval_mesh_object(Evaluator& ev, const Block& b, ObjectDesc& d) {
  d.kind = ObjectDesc::Kind::Shape;
  MeshEvaluation m(ev, b, d);
  if (b.word == "mesh") m.mesh();
  else if (b.word == "mesh2") m.mesh2();
  else m.polygon();
}

}  // namespace pss
