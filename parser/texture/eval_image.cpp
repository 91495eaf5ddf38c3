// image_map { }, bump_map { }, image_pattern { }: [type] "file" [gamma g | gamma srgb]
// [premultiplied b] then map_type, once, interpolate, filter/transmit (all | index, amount),
// use_color / use_index / use_alpha and bump_size. The file is found like an include file
// (the scene's folder, then the include path) under the file-access policy, read once per
// scene, and its gamma decided as POV-Ray 3.7 does (measured: an 8-bit PNG on an ambient-only
// plane comes out with its own levels in a 3.7 scene, whatever assumed_gamma, and in a legacy
// scene without assumed_gamma; a legacy scene that sets assumed_gamma 1 shows it brighter, the
// file read as linear).
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/function/function.h"

#include "parser/evaluator.h"

namespace pss {

namespace {

const char* use_name(ImageUse use) {
  switch (use) {
    case ImageUse::ImageMap: return "image_map";
    case ImageUse::BumpMap: return "bump_map";
    case ImageUse::ImagePattern: return "image_pattern";
    case ImageUse::MaterialMap: return "material_map";
  }
  return "image";
}

// What an image block says besides the file name.
struct ImageBlock {
  ImageFormat format = ImageFormat::Unknown;
  ImageMapOptions options;
  bool gamma_given = false, premultiplied_given = false, premultiplied = false;
  ImageGamma gamma;  // when gamma_given
};

double number_arg(Evaluator& ev, const Item& it, size_t i) {
  return Evaluator::require_finite(ev.eval_float(*it.args[i]), it.args[i]->loc, "'" + it.word + "'");
}

// The file's own keywords: the type, gamma, premultiplied. False for any other item.
bool file_keyword(Evaluator& ev, const Item& it, ImageBlock& out) {
  const std::string& w = it.word;
  ImageFormat f;
  if (it.kind == ItemKind::Keyword && it.args.empty() && image_format_keyword(w, f)) {
    out.format = f;
  } else if (w == "gamma") {
    out.gamma_given = true;
    if (it.args[0]->kind == ExprKind::Ident && it.args[0]->text == "srgb") {
      out.gamma.kind = ImageGamma::Kind::Srgb;
    } else {
      const double g = number_arg(ev, it, 0);
      if (!(g > 0)) throw_error(it.args[0]->loc, "the image gamma must be positive (or srgb)");
      out.gamma.kind = ImageGamma::Kind::Power;
      out.gamma.gamma = g;
    }
  } else if (w == "premultiplied") {
    out.premultiplied_given = true;
    out.premultiplied = number_arg(ev, it, 0) != 0;
  } else {
    return false;
  }
  return true;
}

// map_type, once, interpolate, and the keywords of one use (the grammar's kImage table).
// False for a keyword this use does not take.
bool map_keyword(Evaluator& ev, const Item& it, ImageUse use, ImageMapOptions& o, double* bump_size) {
  const std::string& w = it.word;
  if (w == "map_type") {
    const double m = number_arg(ev, it, 0);
    if (m != 0 && m != 1 && m != 2 && m != 5)
      throw_error(it.args[0]->loc, "map_type must be 0 (planar), 1 (spherical), 2 (cylindrical) or 5 (torus)");
    o.map_type = static_cast<int>(m);
  } else if (w == "once") {
    o.once = true;
  } else if (w == "interpolate") {
    const double m = number_arg(ev, it, 0);
    if (m != 0 && m != 2 && m != 3 && m != 4)
      throw_error(it.args[0]->loc, "interpolate must be 2 (bilinear), 3 (bicubic, done as bilinear) or 4 (normalized distance)");
    o.interpolate = static_cast<int>(m);
  } else if ((w == "use_color" || w == "use_colour" || w == "use_index") && use != ImageUse::ImageMap) {
    // image_pattern takes use_index but reads the grey value anyway (measured on a palette
    // PNG); bump_map uses the index.
    const bool index = w == "use_index" && use == ImageUse::BumpMap;
    o.use = index ? ImageMapOptions::Use::Index : ImageMapOptions::Use::Color;
  } else if (w == "use_alpha" && use == ImageUse::ImagePattern) {
    o.use = ImageMapOptions::Use::Alpha;
  } else if (w == "bump_size" && use == ImageUse::BumpMap) {
    *bump_size = number_arg(ev, it, 0);
  } else if ((w == "filter" || w == "transmit") && use == ImageUse::ImageMap) {
    const double amount = number_arg(ev, it, it.has_arg ? 1 : 0);
    if (!it.has_arg) {
      (w == "filter" ? o.filter_all : o.transmit_all) = amount;
      if (w == "transmit") o.transmit_all_given = true;
      return true;
    }
    const double index = number_arg(ev, it, 0);
    if (index < 0 || index > 65535 || index != static_cast<int>(index))
      throw_error(it.args[0]->loc, "the palette index of '" + w + "' must be a whole number from 0");
    (w == "filter" ? o.filter : o.transmit)[static_cast<int>(index)] = amount;
  } else {
    return false;
  }
  return true;
}

// premultiplied b: the file's alpha is associated (b) or straight (!b), whatever its format's
// rule (PNG, TGA straight; EXR associated). The data is kept straight.
void apply_premultiplied(ImageFileData& img, bool premultiplied, bool exr) {
  if (!img.has_alpha || premultiplied == exr) return;
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    const float a = img.rgba[i + 3];
    const float k = premultiplied ? (a > 0 ? 1 / a : 1) : a;  // exr read as straight: undo
    for (int c = 0; c < 3; ++c) img.rgba[i + c] *= k;
  }
}

// Bump maps and image patterns read the stored values as they are unless told; an image_map
// decodes the file's encoding to the scene's working gamma in a 3.7 scene.
ImageGamma decide_gamma(const ImageBlock& blk, ImageUse use, const ImageFileData& data, double version,
                        double working_gamma) {
  ImageGamma g;
  g.working_gamma = working_gamma;
  if (blk.gamma_given) {
    g.kind = blk.gamma.kind;
    g.gamma = blk.gamma.gamma;
    if (use != ImageUse::ImageMap) g.working_gamma = 1;
  } else if (use != ImageUse::ImageMap || version < 3.7) {
    g.kind = ImageGamma::Kind::None;
  } else if (data.linear) {
    g.kind = ImageGamma::Kind::Linear;
  } else if (data.file_gamma > 0) {
    g.kind = ImageGamma::Kind::Power;
    g.gamma = data.file_gamma;
  } else {
    g.kind = ImageGamma::Kind::Srgb;
  }
  return g;
}

}  // namespace

// function W, H { F }: an image of F, pixel (i, j) holding F(i / (W - 1), j / (H - 1), 0) with
// j counted from the top, so that the image shows F upside down over the unit square of the x-y
// plane (measured on POV-Ray 3.7); 16 bits a channel (r3_4 "Function Image"); a pigment
// function gives colours, any other function grey.
ImageFileData Evaluator::function_image(const Block& b) {
  const double w = eval_float(*b.positional.at(0)), h = eval_float(*b.positional.at(1));
  if (!(w >= 2 && h >= 2 && w <= kMaxImageSide && h <= kMaxImageSide && w * h <= double(kMaxImagePixels)))
    throw_error(b.positional[0]->loc, "a function image's resolution must be from 2 x 2 to " +
                                          std::to_string(kMaxImageSide) + " a side and " +
                                          std::to_string(kMaxImagePixels) + " pixels");
  const Value f = eval(*b.positional.at(2));
  if (!f.function || !f.function->unavailable().empty())
    throw_error(b.positional[2]->loc, f.function ? f.function->unavailable() : std::string("a function image needs a function"));
  ImageFileData img;
  img.width = static_cast<int>(w), img.height = static_cast<int>(h);
  img.rgba.resize(4 * static_cast<size_t>(img.width) * static_cast<size_t>(img.height));
  auto level = [](double v) { return static_cast<float>(std::floor(std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0) * 65535) / 65535); };
  for (int r = 0; r < img.height; ++r)
    for (int c = 0; c < img.width; ++c) {
      const double args[3] = {double(c) / (img.width - 1), double(r) / (img.height - 1), 0};
      RGB rgb = RGB::Constant(0);
      if (f.function->kind() == Function::Kind::Pigment) rgb = f.function->eval_color(args, function_ctx_).rgb;
      else rgb = RGB::Constant(f.function->eval(args, function_ctx_));
      // Row r of the file (from the top) holds y = r / (H - 1): POV-Ray's function image is
      // upside down in the unit square (measured, tests/reference 38_average_material).
      float* px = &img.rgba[4 * (static_cast<size_t>(r) * static_cast<size_t>(img.width) + static_cast<size_t>(c))];
      for (int k = 0; k < 3; ++k) px[k] = level(rgb[k]);
      px[3] = 1;
    }
  return img;
}

std::shared_ptr<const ImageMap> Evaluator::eval_image(const Block& b, ImageUse use, double* bump_size) {
  ImageBlock blk;
  if (b.positional.size() == 3) {  // a function image: its values as they are (no file gamma)
    walk(b.items, [&](const Item& it) {
      if (use == ImageUse::MaterialMap && (it.word == "texture" || is_transform_keyword(it.word))) return;
      if (!map_keyword(*this, it, use, blk.options, bump_size)) not_allowed(it, use_name(use));
    });
    if (use == ImageUse::MaterialMap) blk.options.use = ImageMapOptions::Use::Material;
    blk.options.gamma.kind = ImageGamma::Kind::None;
    return std::make_shared<ImageMap>(function_image(b), blk.options);
  }
  const Expr& name_expr = *b.positional.at(0);
  const std::string name = eval_string(name_expr);
  walk(b.items, [&](const Item& it) {
    // A material_map's textures and transforms are its caller's (eval_material_map).
    if (use == ImageUse::MaterialMap && (it.word == "texture" || is_transform_keyword(it.word))) return;
    if (!file_keyword(*this, it, blk) && !map_keyword(*this, it, use, blk.options, bump_size))
      not_allowed(it, use_name(use));
  });
  if (blk.format == ImageFormat::Unknown) blk.format = image_format_of_name(name);
  if (use == ImageUse::MaterialMap) blk.options.use = ImageMapOptions::Use::Material;

  // Found like an include file, from the folder of the file that names it.
  const std::filesystem::path folder = std::filesystem::path(name_expr.loc.file_name()).parent_path();
  const FileLookup found = find_file(name, folder.empty() ? std::string(".") : folder.string(), "image file");
  if (found.path.empty()) throw_error(name_expr.loc, found.error);
  std::shared_ptr<const ImageFileData>& cached = image_files_[found.path + '\n' + image_format_name(blk.format)];
  if (!cached) {
    try {
      cached = std::make_shared<ImageFileData>(read_image_file(found.path, blk.format));
    } catch (const ImageFileError& e) {
      throw_error(name_expr.loc, "cannot read image file \"" + name + "\": " + e.what());
    }
  }
  const ImageFileData* data = cached.get();
  ImageFileData adjusted;
  if (blk.premultiplied_given && data->has_alpha) {
    adjusted = *data;
    apply_premultiplied(adjusted, blk.premultiplied, blk.format == ImageFormat::Exr || data->linear);
    data = &adjusted;
  }
  const double version = version_set_ ? version_ : 3.62;
  const double working = assumed_gamma_given_ ? desc_.globals.assumed_gamma : 1.0;
  blk.options.gamma = decide_gamma(blk, use, *data, version, working);
  return std::make_shared<ImageMap>(*data, blk.options);
}

}  // namespace pss
