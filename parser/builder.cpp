#include "parser/builder.h"

#include <chrono>
#include <filesystem>
#include <map>

#include "csg/clipped.h"
#include "csg/csg_node.h"

namespace pss {

namespace {

// ShapeArgs over a primitive's evaluated arguments.
class EvaluatedShapeArgs final : public ShapeArgs {
 public:
  EvaluatedShapeArgs(const ObjectDesc& d, const FileFinder& find, std::vector<std::string>& warnings,
                     const Transform& world)
      : d_(d), v_(*d.args), find_(find), warnings_(warnings), world_(world) {}

  double number(int i) const override { return at(i, ValueKind::Float).v[0]; }
  Vec3 vector(int i) const override {
    const Value& v = at(i, ValueKind::Vector);
    return {v.v[0], v.v[1], v.v[2]};
  }
  std::string string(int i) const override { return at(i, ValueKind::String).s; }
  std::vector<double> coefficients(int i) const override { return at(i, ValueKind::Vector).v; }
  int count() const override { return static_cast<int>(v_.positional.size()); }
  std::vector<double> components(int i) const override {
    if (i < 0 || i >= count()) throw ShapeError("argument " + std::to_string(i + 1) + " is missing");
    return v_.positional[static_cast<size_t>(i)].v;
  }
  bool flag(const std::string& k) const override { return v_.flags.count(k) > 0; }
  std::optional<double> keyword_number(const std::string& k) const override {
    auto it = v_.numbers.find(k);
    return it == v_.numbers.end() ? std::nullopt : std::optional<double>(it->second);
  }
  std::optional<std::string> keyword_word(const std::string& k) const override {
    auto it = v_.words.find(k);
    return it == v_.words.end() ? std::nullopt : std::optional<std::string>(it->second);
  }
  // A file that is missing or may not be read is reported at the string that names it.
  std::string resolve_path(const std::string& path) const override {
    const std::filesystem::path folder = std::filesystem::path(d_.loc.file_name()).parent_path();
    const FileLookup found = find_(path, folder.empty() ? std::string(".") : folder.string(), "file");
    if (found.path.empty()) throw_error(location_of_string(path), d_.keyword + ": " + found.error);
    return found.path;
  }
  std::shared_ptr<const Function> function(int i) const override { return at(i, ValueKind::Function).function; }
  std::optional<std::vector<double>> keyword_numbers(const std::string& k) const override {
    auto it = v_.lists.find(k);
    return it == v_.lists.end() ? std::nullopt : std::optional<std::vector<double>>(it->second);
  }
  std::optional<NestedShapeArgs> keyword_object(const std::string& k) const override {
    auto it = v_.objects.find(k);
    if (it == v_.objects.end()) return std::nullopt;
    const ObjectDesc& o = *it->second;
    NestedShapeArgs n;
    n.keyword = o.keyword;
    if (o.kind == ObjectDesc::Kind::Shape && o.args)
      for (const Value& v : o.args->positional) n.values.push_back(v.v);
    n.transformed = !o.xf.is_identity() || o.texture || o.inverse || !o.clipped_by.empty();
    return n;
  }
  std::string warning_prefix() const override { return format_warning(d_.loc, d_.keyword + ": "); }
  void warn(const std::string& message) const override {
    warnings_.push_back(format_warning(d_.loc, d_.keyword + ": " + message));
  }
  Eigen::Matrix3d world_linear() const override { return world_.matrix().topLeftCorner<3, 3>(); }

 private:
  const ObjectDesc& d_;
  const ShapeValues& v_;
  const FileFinder& find_;
  std::vector<std::string>& warnings_;
  const Transform& world_;

  // Factories pass resolve_path a string argument they read: the first one equal to it.
  FileLoc location_of_string(const std::string& s) const {
    for (size_t i = 0; i < v_.positional.size() && i < v_.positional_locs.size(); ++i)
      if (v_.positional[i].kind == ValueKind::String && v_.positional[i].s == s) return v_.positional_locs[i];
    return d_.loc;
  }

  const Value& at(int i, ValueKind k) const {
    if (i < 0 || static_cast<size_t>(i) >= v_.positional.size() || v_.positional[static_cast<size_t>(i)].kind != k)
      throw ShapeError("argument " + std::to_string(i + 1) + " is missing or of the wrong type");
    return v_.positional[static_cast<size_t>(i)];
  }
};

struct Inherited {
  std::shared_ptr<const Texture> texture;    // already in world space
  std::shared_ptr<const Texture> interior_texture;
  std::shared_ptr<const Interior> interior;
  bool no_shadow = false;
  bool hollow = false;
  Visibility visibility;
  LightGroup* group = nullptr;  // the innermost light_group: its objects' lights
};

class Builder {
 public:
  Builder(Scene& scene, const FileFinder& find) : scene_(scene), find_(find) {
    auto tex = std::make_shared<Texture>();
    tex->pigment = std::make_shared<Pigment>();  // black
    default_texture_ = tex;
  }

  void build(const ObjectDesc& d, const Transform& parent, const Inherited& in,
             std::vector<std::unique_ptr<Object>>& out) {
    const Transform world = d.xf.then(parent);
    Inherited mine = in;
    if (d.texture) mine.texture = parent.is_identity() ? d.texture : transformed(d.texture, parent);
    if (d.interior_texture)
      mine.interior_texture = parent.is_identity() ? d.interior_texture : transformed(d.interior_texture, parent);
    if (d.interior) mine.interior = d.interior;
    mine.no_shadow = in.no_shadow || d.no_shadow;
    mine.hollow = in.hollow || d.hollow;
    mine.visibility = in.visibility.with(d.visibility);
    switch (d.kind) {
      case ObjectDesc::Kind::Light: {
        Light l = d.light;
        l.position = world.point(l.position);
        l.point_at = world.point(l.point_at);
        l.axis1 = world.vector(l.axis1);
        l.axis2 = world.vector(l.axis2);
        if (d.projected_through) l.projected_through = build_alone(*d.projected_through, world);
        l.prepare();
        (in.group ? in.group->lights : scene_.lights).push_back(l);
        // looks_like: the shape is placed at the light's position, then moves with the light.
        for (const auto& c : d.children)
          build(*c, Transform::translate(d.light.position).then(world), mine, out);
        return;
      }
      case ObjectDesc::Kind::Shape: {
        // Copies of one declared object share its evaluated arguments, and so its shape.
        std::shared_ptr<const Shape>& shape = shapes_[d.args.get()];
        if (!shape && d.args->built) {  // meshes, blobs, height fields: made by the evaluator
          shape = d.args->built;
          scene_.shapes.push_back(shape);
        }
        try {
          if (!shape && !d.shape->factory) throw ShapeError("this primitive is not available in this build");
          if (!shape) {
            const auto t0 = std::chrono::steady_clock::now();
            EvaluatedShapeArgs args(d, find_, scene_.warnings, world);
            shape = d.shape->factory(args);
            scene_.shapes.push_back(shape);
            scene_.seconds_shape_setup += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          }
        } catch (const ShapeError& e) {
          // Most factories start their message with the shape's name; add it if not.
          const std::string msg = e.what();
          throw_error(d.loc, msg.rfind(d.keyword + ":", 0) == 0 ? msg : d.keyword + ": " + msg);
        }
        auto prim = std::make_unique<Primitive>(shape, world);
        prim->texture = mine.texture ? mine.texture : default_texture_;
        prim->interior_texture = mine.interior_texture;
        for (const auto& t : d.surface_textures)
          prim->surface_textures.push_back(!t ? nullptr : parent.is_identity() ? t : transformed(t, parent));
        prim->interior = mine.interior;
        prim->no_shadow = mine.no_shadow;
        prim->hollow = mine.hollow;
        prim->visibility = mine.visibility;
        prim->light_group = mine.group;
        if (d.inverse) prim->invert();
        out.push_back(clipped_and_bounded(d, world, std::move(prim)));
        return;
      }
      case ObjectDesc::Kind::Csg: {
        if (d.light_group) mine.group = open_group(d, in.group);
        std::vector<std::unique_ptr<Object>> children;
        for (const auto& c : d.children) build(*c, world, mine, children);
        if (children.empty()) return;  // e.g. a union holding only lights
        std::unique_ptr<Object> node = d.difference ? make_difference(std::move(children))
                                                    : std::make_unique<CsgNode>(d.op, std::move(children));
        if (d.inverse) node->invert();
        out.push_back(clipped_and_bounded(d, world, std::move(node)));
        return;
      }
    }
  }

  // A copied group's lights grow by its enclosing groups', once every group has its own
  // (enclosing groups come first in the list, so theirs are complete by then).
  void finish_groups() {
    for (const auto& [group, enclosing] : inherits_)
      group->lights.insert(group->lights.end(), enclosing->lights.begin(), enclosing->lights.end());
  }

 private:
  // A new light group for d's objects, filled as its lights are built. global_lights is the
  // outermost group's (measured: an inner group's own setting changes nothing).
  LightGroup* open_group(const ObjectDesc& d, LightGroup* enclosing) {
    auto group = std::make_unique<LightGroup>();
    group->global_lights = enclosing ? enclosing->global_lights : d.global_lights;
    if (d.copied_group && enclosing) inherits_.emplace_back(group.get(), enclosing);
    scene_.light_groups.push_back(std::move(group));
    return scene_.light_groups.back().get();
  }

  // An object built on its own, outside the scene (a light's projected_through).
  std::shared_ptr<const Object> build_alone(const ObjectDesc& d, const Transform& world) {
    std::vector<std::unique_ptr<Object>> built;
    build(d, world, Inherited{}, built);
    if (built.size() != 1) throw_error(d.loc, "projected_through needs an object with surfaces");
    return std::shared_ptr<const Object>(std::move(built[0]));
  }

  // clipped_by / bounded_by wrap the built object; their objects are placed by the object's
  // own world transform (they carry the inverse of what it had when they were given).
  std::unique_ptr<Object> clipped_and_bounded(const ObjectDesc& d, const Transform& world,
                                              std::unique_ptr<Object> o) {
    auto build_all = [&](const std::vector<std::shared_ptr<const ObjectDesc>>& descs) {
      std::vector<std::unique_ptr<Object>> built;
      for (const auto& c : descs) build(*c, world, Inherited{}, built);
      return built;
    };
    if (!d.clipped_by.empty()) o = std::make_unique<ClippedObject>(std::move(o), build_all(d.clipped_by));
    const bool bound_applies = d.kind != ObjectDesc::Kind::Shape || d.shape->takes_bounded_by;
    if (!d.bounded_by.empty() && bound_applies)
      o = std::make_unique<BoundedObject>(std::move(o), build_all(d.bounded_by));
    return o;
  }

  Scene& scene_;
  const FileFinder& find_;
  std::shared_ptr<const Texture> default_texture_;
  std::map<const ShapeValues*, std::shared_ptr<const Shape>> shapes_;
  std::vector<std::pair<LightGroup*, const LightGroup*>> inherits_;  // copied group, enclosing group
};

}  // namespace

std::shared_ptr<const Object> build_pattern_object(const ObjectDesc& d, const FileFinder& find_file) {
  Scene scratch;  // holds nothing we keep: a light in the object lights nothing
  Builder b(scratch, find_file);
  std::vector<std::unique_ptr<Object>> built;
  b.build(d, Transform{}, Inherited{}, built);
  if (built.size() != 1) throw_error(d.loc, "the object pattern needs an object with surfaces");
  return std::shared_ptr<const Object>(std::move(built[0]));
}

Scene build_scene(SceneDesc desc, const FileFinder& find_file) {
  Scene scene;
  scene.camera = desc.camera;
  scene.background = desc.background;
  scene.sky = desc.sky;
  scene.fogs = std::move(desc.fogs);
  scene.rainbows = std::move(desc.rainbows);
  scene.globals = desc.globals;
  scene.warnings = std::move(desc.warnings);
  Builder b(scene, find_file);
  try {
    for (const auto& d : desc.objects) b.build(*d, Transform{}, Inherited{}, scene.objects);
    b.finish_groups();
  } catch (const SceneError& e) {
    if (scene.warnings.empty()) throw;
    throw SceneError(std::move(scene.warnings), e);
  }
  return scene;
}

}  // namespace pss
