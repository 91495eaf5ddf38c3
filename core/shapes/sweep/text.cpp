// text { ttf "font.ttf" "string" thickness, <offset> }: the string's glyph outlines (read with
// FreeType, in font units over units-per-em) in the x-y plane, extruded from z = 0 to
// z = thickness. The outlines are lines and quadratic / cubic Bezier pieces, so the glyphs are
// a prism (core/shapes/sweep/prism.cpp) turned so that its sweep axis is z.
// Layout as POV-Ray 3.7 measures it: the first glyph starts at x = 0 (its left bearing
// dropped); each next one is placed at the running position plus its left bearing minus
// its box's left edge plus the pair's kerning (the font's kern table), and the position then
// advances by the glyph's advance width plus the kerning; `offset` is added after each
// character.
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <cmath>
#include <memory>

#include "core/shapes/shape_util.h"
#include "core/shapes/sweep/sweep_shapes.h"

namespace pss {
namespace {

using namespace sweep;
using shapes_detail::fail;

// The prism's frame is (x, height, z); the text's is (x, y, z = height). Swapping y and z
// maps one to the other both ways, and turns normals the same way.
Vec3 swap_yz(const Vec3& v) { return {v.x(), v.z(), v.y()}; }

class Text final : public Shape {
 public:
  explicit Text(std::unique_ptr<Shape> prism) : prism_(std::move(prism)) {}

  bool intersect(const Ray& ray, double tmin, double tmax, std::vector<LocalCrossing>& out,
                 ThreadContext& ctx) const override {
    const size_t first = out.size();
    Ray r = ray;
    r.origin = swap_yz(ray.origin);
    r.dir = swap_yz(ray.dir);
    const bool in = prism_->intersect(r, tmin, tmax, out, ctx);
    for (size_t i = first; i < out.size(); ++i) out[i].normal = swap_yz(out[i].normal);
    return in;
  }
  bool inside(const Vec3& p) const override { return prism_->inside(swap_yz(p)); }
  AABB bounds() const override {
    const AABB b = prism_->bounds();
    return {swap_yz(b.lo), swap_yz(b.hi)};
  }
  const char* name() const override { return "text"; }

 private:
  std::unique_ptr<Shape> prism_;
};

struct FreeTypeLibrary {
  FT_Library lib = nullptr;
  FreeTypeLibrary() {
    if (FT_Init_FreeType(&lib)) fail("text", "FreeType did not start");
  }
  ~FreeTypeLibrary() { FT_Done_FreeType(lib); }
};

struct Face {
  FT_Face face = nullptr;
  ~Face() {
    if (face) FT_Done_Face(face);
  }
};

// The outline decomposer's state: pieces in font units, moved by `shift`.
struct OutlineSink {
  std::vector<CurveSegment>* out;
  Vec2 shift, pen;
  double scale;
  Vec2 at(const FT_Vector* v) const { return shift + scale * Vec2(double(v->x), double(v->y)); }
};

int move_to(const FT_Vector* to, void* user) {
  auto* s = static_cast<OutlineSink*>(user);
  s->pen = s->at(to);
  return 0;
}
int line_to(const FT_Vector* to, void* user) {
  auto* s = static_cast<OutlineSink*>(user);
  const Vec2 p = s->at(to);
  if (p != s->pen) s->out->push_back(line_segment(s->pen, p));
  s->pen = p;
  return 0;
}
int conic_to(const FT_Vector* control, const FT_Vector* to, void* user) {
  auto* s = static_cast<OutlineSink*>(user);
  const Vec2 p = s->at(to);
  s->out->push_back(quadratic_bezier_segment(s->pen, s->at(control), p));
  s->pen = p;
  return 0;
}
int cubic_to(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
  auto* s = static_cast<OutlineSink*>(user);
  const Vec2 p = s->at(to);
  s->out->push_back(bezier_segment(s->pen, s->at(c1), s->at(c2), p));
  s->pen = p;
  return 0;
}

// POV-Ray's choice of character map for plain text: Macintosh Roman, then Microsoft Unicode,
// Unicode, Microsoft symbol (whose codes sit at 0xF000 + the character).
bool select_charmap(FT_Face face, unsigned& code_base) {
  const int prefs[4][2] = {{1, 0}, {3, 1}, {0, 3}, {3, 0}};
  for (const auto& p : prefs)
    for (int i = 0; i < face->num_charmaps; ++i) {
      FT_CharMap m = face->charmaps[i];
      if (m->platform_id == p[0] && m->encoding_id == p[1] && FT_Set_Charmap(face, m) == 0) {
        code_base = (p[0] == 3 && p[1] == 0) ? 0xF000 : 0;
        return true;
      }
    }
  return face->num_charmaps > 0 && FT_Set_Charmap(face, face->charmaps[0]) == 0;
}

// UTF-8 to code points (bytes that are not UTF-8 are taken as Latin-1).
std::vector<unsigned> code_points(const std::string& s) {
  std::vector<unsigned> out;
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    bool ok = len > 0 && i + static_cast<size_t>(len) <= s.size();
    unsigned cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
    for (int k = 1; ok && k < len; ++k) {
      const unsigned char b = static_cast<unsigned char>(s[i + static_cast<size_t>(k)]);
      ok = (b >> 6) == 2;
      cp = (cp << 6) | (b & 0x3F);
    }
    out.push_back(ok ? cp : c);
    i += ok ? static_cast<size_t>(len) : 1;
  }
  return out;
}

std::vector<CurveSegment> layout(FT_Face face, const std::string& text, const Vec3& offset) {
  unsigned base = 0;
  if (!select_charmap(face, base)) fail("text", "the font has no usable character map");
  const double fu = 1.0 / face->units_per_EM;
  const FT_Outline_Funcs funcs = {&move_to, &line_to, &conic_to, &cubic_to, 0, 0};
  std::vector<CurveSegment> out;
  Vec2 pos(0, 0);
  FT_UInt last = 0;
  bool first = true;
  for (const unsigned cp : code_points(text)) {
    FT_UInt g = FT_Get_Char_Index(face, base + cp);
    if (g == 0 && base) g = FT_Get_Char_Index(face, cp);
    if (FT_Load_Glyph(face, g, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING) || face->glyph->format != FT_GLYPH_FORMAT_OUTLINE)
      fail("text", "glyph " + std::to_string(g) + " of the font could not be read");
    FT_BBox box;
    FT_Outline_Get_CBox(&face->glyph->outline, &box);
    const double lsb = double(face->glyph->metrics.horiBearingX), advance = double(face->glyph->metrics.horiAdvance);
    const double xmin = face->glyph->outline.n_points > 0 ? double(box.xMin) : lsb;
    Vec2 at;
    if (first) {
      at = Vec2(-xmin * fu, 0);
      pos = Vec2((advance - lsb) * fu, 0);
    } else {
      FT_Vector kern{0, 0};
      if (FT_HAS_KERNING(face)) FT_Get_Kerning(face, last, g, FT_KERNING_UNSCALED, &kern);
      const double kx = std::max<double>(double(kern.x), -double(face->units_per_EM));
      at = pos + Vec2((lsb - xmin + kx) * fu, 0);
      pos[0] += (advance + kx) * fu;
    }
    OutlineSink sink{&out, at, Vec2::Zero(), fu};
    FT_Outline_Decompose(&face->glyph->outline, &funcs, &sink);
    pos += Vec2(offset.x(), offset.y());
    last = g;
    first = false;
  }
  return out;
}

// The font file as includes are found; like POV-Ray, a name not found as written is tried
// with ".ttf" appended (lights/circular.pov asks for "cyrvetic").
std::string font_path(const ShapeArgs& args, const std::string& name) {
  try {
    return args.resolve_path(name);
  } catch (const std::exception&) {
    try {
      return args.resolve_path(name + ".ttf");
    } catch (const std::exception&) {
    }
    throw;  // the error about the name as written
  }
}

}  // namespace

std::unique_ptr<Shape> make_text(const ShapeArgs& args) {
  if (!args.flag("ttf")) fail("text", "needs 'ttf \"font.ttf\"' (the only font type)");
  const std::string font = font_path(args, args.string(0));
  const double thickness = args.number(2);
  const Vec3 offset = args.vector(3);
  if (!std::isfinite(thickness) || !shapes_detail::finite(offset)) fail("text", "thickness and offset must be finite");
  static thread_local FreeTypeLibrary ft;  // FreeType objects are not shared across threads
  Face f;
  if (FT_New_Face(ft.lib, font.c_str(), 0, &f.face)) fail("text", "cannot read the font file '" + font + "'");
  if (!FT_IS_SCALABLE(f.face)) fail("text", "'" + font + "' has no outlines");
  std::vector<CurveSegment> segs = layout(f.face, args.string(1), offset);
  double h1 = 0, h2 = thickness;
  return std::make_unique<Text>(make_prism(ClosedCurves(std::move(segs)), h1, h2, false, false));
}

}  // namespace pss
