// height_field { [type] "file" | function W, H { F } smooth water_level w hierarchy [b] }: the
// heights as POV-Ray 3.7 takes them (16-bit steps of 1/65536; measured with trace()):
// a palette image's index * 256, a grey image's value * 65535, a colour image's red byte as
// the high and green byte as the low byte (the TGA/PPM 16-bit convention), a function's
// value at <column / (W-1), row / (H-1), 0> clamped to [0, 1] * 65535. Image row 0 (the top)
// lies at z = 1, and so does a function's y = 0.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/shapes/implicit/height_field.h"
#include "core/texture/image_file.h"
#include "parser/evaluator.h"

namespace pss {

namespace {

constexpr double kSteps = 65536;  // POV-Ray's heights are 16-bit: y = value / 65536

// From rows top first (image order) to the grid's z = 0 first.
void flip_rows(std::vector<double>& h, int columns, int rows) {
  for (int r = 0; r < rows / 2; ++r)
    std::swap_ranges(h.begin() + static_cast<long>(r) * columns, h.begin() + static_cast<long>(r + 1) * columns,
                     h.begin() + static_cast<long>(rows - 1 - r) * columns);
}

double height_of(const ImageFileData& img, size_t pixel) {
  if (!img.index.empty()) return img.index[pixel] * 256.0 / kSteps;
  const float* p = &img.rgba[4 * pixel];
  if (img.gray) return std::round(std::clamp(double(p[0]), 0.0, 1.0) * 65535) / kSteps;
  const double hi = std::round(std::clamp(double(p[0]), 0.0, 1.0) * 255), lo = std::round(std::clamp(double(p[1]), 0.0, 1.0) * 255);
  return (hi * 256 + lo) / kSteps;
}

}  // namespace

std::vector<double> Evaluator::height_field_image(const Block& b, int& columns, int& rows) {
  const Expr& name_expr = *b.positional.at(0);
  const std::string name = eval_string(name_expr);
  ImageFormat format = ImageFormat::Unknown;
  for (const Item& it : b.items)
    if (it.kind == ItemKind::Keyword && it.args.empty()) image_format_keyword(it.word, format);
  if (format == ImageFormat::Unknown) format = image_format_of_name(name);
  const std::filesystem::path folder = std::filesystem::path(name_expr.loc.file_name()).parent_path();
  const FileLookup found = find_file(name, folder.empty() ? std::string(".") : folder.string(), "image file");
  if (found.path.empty()) throw_error(name_expr.loc, found.error);
  std::shared_ptr<const ImageFileData>& cached = image_files_[found.path + '\n' + image_format_name(format)];
  if (!cached) {
    try {
      cached = std::make_shared<ImageFileData>(read_image_file(found.path, format));
    } catch (const ImageFileError& e) {
      throw_error(name_expr.loc, "cannot read image file \"" + name + "\": " + e.what());
    }
  }
  columns = cached->width, rows = cached->height;
  std::vector<double> h(static_cast<size_t>(columns) * static_cast<size_t>(rows));
  for (size_t i = 0; i < h.size(); ++i) h[i] = height_of(*cached, i);
  flip_rows(h, columns, rows);
  return h;
}

std::vector<double> Evaluator::height_field_function(const Block& b, int& columns, int& rows) {
  const double w = eval_float(*b.positional.at(0)), hgt = eval_float(*b.positional.at(1));
  if (!(w >= 2 && hgt >= 2 && w <= kMaxImageSide && hgt <= kMaxImageSide && w * hgt <= double(kMaxHeightFieldPoints)))
    throw_error(b.positional[0]->loc, "height_field: the function's resolution must be from 2 x 2 to " +
                                          std::to_string(kMaxImageSide) + " a side and " +
                                          std::to_string(kMaxHeightFieldPoints) + " points");
  columns = static_cast<int>(w), rows = static_cast<int>(hgt);
  const Value f = eval(*b.positional.at(2));
  if (!f.function || !f.function->unavailable().empty())
    throw_error(b.positional[2]->loc, "height_field: " + (f.function ? f.function->unavailable() : std::string("needs a function")));
  std::vector<double> h(static_cast<size_t>(columns) * static_cast<size_t>(rows));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const double args[3] = {double(c) / (columns - 1), double(r) / (rows - 1), 0};
      const double v = f.function->eval(args, function_ctx_);
      h[static_cast<size_t>(r) * static_cast<size_t>(columns) + static_cast<size_t>(c)] =
          std::floor(std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0) * 65535) / kSteps;
    }
  flip_rows(h, columns, rows);
  return h;
}

void Evaluator::eval_height_field(const Block& b, ObjectDesc& d) {
  d.kind = ObjectDesc::Kind::Shape;
  d.shape = find_shape("height_field");
  HeightFieldParams p;
  p.heights = b.positional.size() == 3 ? height_field_function(b, p.columns, p.rows)
                                       : height_field_image(b, p.columns, p.rows);
  walk(b.items, [&](const Item& it) {
    ImageFormat f;
    if (it.kind == ItemKind::Keyword && it.args.empty() && image_format_keyword(it.word, f)) return;
    if (it.word == "gamma" || it.word == "premultiplied") return;  // heights are the file's raw values
    if (it.word == "smooth") p.smooth = true;
    else if (it.word == "water_level") p.water_level = eval_float(*it.args[0]);
    else if (it.word == "hierarchy") (void)(it.has_arg && eval_float(*it.args[0]));
    else object_modifier(d, it, "height_field");
  });
  auto args = std::make_shared<ShapeValues>();
  try {
    args->built = make_height_field(std::move(p));
  } catch (const ShapeError& e) {
    throw_error(b.loc, e.what());
  }
  d.args = args;
}

}  // namespace pss
