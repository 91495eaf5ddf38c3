// Appearance: texture { }, pigment { } (solid colours and checker); finish { } and
// interior { } are in eval_finish.cpp.
// Each body starts from a given value (an identifier or the object's current one) and edits it.
#include "parser/evaluator.h"
#include "parser/grammar.h"
#include "parser/pattern_registry.h"

namespace pss {

namespace {

std::shared_ptr<const Pigment> solid(const Color& c) { return Pigment::solid(c); }

// The arguments of a pattern written without parameters.
struct NoPatternArgs final : PatternArgs {
  bool has(const std::string&) const override { return false; }
  double number(const std::string&, double fallback) const override { return fallback; }
  Vec3 vector(const std::string&, const Vec3& fallback) const override { return fallback; }
  std::vector<double> numbers(const std::string&) const override { return {}; }
  std::string word(const std::string&) const override { return {}; }
  std::string resolve_path(const std::string& path) const override { return path; }
  void warn(const std::string&) const override {}
};

}  // namespace

// texture -> '{' [Identifier] { pigment | finish | transform } '}'
std::shared_ptr<const Texture> Evaluator::eval_texture(const Block& b, std::shared_ptr<const Texture> start) {
  auto tex = std::make_shared<Texture>(start ? *start : Texture{});
  if (!tex->pigment) tex->pigment = solid(Color{});  // POV-Ray's default pigment is black
  std::shared_ptr<const Texture> out = tex;
  walk(b.items, [&](const Item& it) {
    auto edit = std::make_shared<Texture>(*out);
    if (it.kind == ItemKind::Expr) {
      const Value v = eval(*it.args[0]);
      if (v.kind != ValueKind::Texture)
        throw_error(it.loc, std::string("expected a texture identifier, found ") + kind_name(v.kind));
      out = v.texture;
      return;
    }
    if (it.word == "pigment") edit->pigment = eval_pigment(*it.block, edit->pigment);
    else if (it.word == "finish") edit->finish = *eval_finish(*it.block, edit->finish);
    else if (is_transform_keyword(it.word)) {
      out = transformed(out, eval_transform(it));
      return;
    } else not_allowed(it, "texture");
    out = edit;
  });
  return out;
}

// pigment -> '{' [colour | Identifier] [checker [entry [','] [entry]]] { transform } '}'
std::shared_ptr<const Pigment> Evaluator::eval_pigment(const Block& b, std::shared_ptr<const Pigment> start) {
  std::shared_ptr<const Pigment> out = start ? start : solid(Color{});
  walk(b.items, [&](const Item& it) {
    if (it.kind == ItemKind::Expr) {
      const Value v = eval(*it.args[0]);
      if (v.kind == ValueKind::Pigment) out = v.pigment;
      else out = solid(to_color(v, it.loc));
      return;
    }
    if (it.word == "checker") {
      const PatternEntry& checker = *find_pattern("checker");
      auto p = std::make_shared<Pigment>();
      p->kind = Pigment::Kind::List;
      p->pattern = Pattern(checker.factory(NoPatternArgs{}), {});
      for (const auto& rgb : checker.default_list) p->list.push_back(solid(Color{RGB(rgb[0], rgb[1], rgb[2]), 0, 0}));
      for (size_t i = 0; i < it.body.size(); ++i) {
        const Item& entry = it.body[i];
        if (entry.kind == ItemKind::Block) {
          p->list[i] = eval_pigment(*entry.block, nullptr);
        } else {
          const Value v = eval(*entry.args[0]);
          p->list[i] = v.kind == ValueKind::Pigment ? v.pigment : solid(to_color(v, entry.loc));
        }
      }
      out = p;
    } else if (is_transform_keyword(it.word)) {
      out = transformed(out, eval_transform(it));
    } else {
      not_allowed(it, "pigment");
    }
  });
  return out;
}

}  // namespace pss
