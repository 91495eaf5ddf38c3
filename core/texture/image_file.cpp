#include "core/texture/image_file.h"

#include <ImfArray.h>
#include <ImfRgbaFile.h>
#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>

namespace pss {

namespace {

struct FormatName {
  const char* word;
  ImageFormat format;
};
// The BITMAP_TYPE keywords (r3_4 "Image Map"), in one place.
constexpr FormatName kFormats[] = {
    {"png", ImageFormat::Png}, {"jpeg", ImageFormat::Jpeg}, {"tga", ImageFormat::Tga},
    {"gif", ImageFormat::Gif}, {"ppm", ImageFormat::Ppm},   {"pgm", ImageFormat::Pgm},
    {"hdr", ImageFormat::Hdr}, {"exr", ImageFormat::Exr},   {"iff", ImageFormat::Iff},
    {"tiff", ImageFormat::Tiff}, {"sys", ImageFormat::Sys}};

constexpr size_t kMaxFileBytes = size_t(512) << 20;

std::vector<unsigned char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw ImageFileError("cannot open the file");
  const std::streamoff size = in.tellg();
  if (size < 0) throw ImageFileError("cannot read the file");
  if (static_cast<uint64_t>(size) > kMaxFileBytes) throw ImageFileError("the file is larger than 512 MiB");
  std::vector<unsigned char> bytes(static_cast<size_t>(size));
  in.seekg(0);
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size)) throw ImageFileError("cannot read the file");
  if (bytes.empty()) throw ImageFileError("the file is empty");
  return bytes;
}

void check_dimensions(int64_t w, int64_t h) {
  if (w <= 0 || h <= 0) throw ImageFileError("the image has no pixels");
  if (w > kMaxImageSide || h > kMaxImageSide || w * h > kMaxImagePixels)
    throw ImageFileError("the image is " + std::to_string(w) + "x" + std::to_string(h) +
                         " pixels; at most " + std::to_string(kMaxImageSide) + " a side and " +
                         std::to_string(kMaxImagePixels) + " pixels are read");
}

uint32_t be32(const unsigned char* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

// What stb_image does not report of a PNG: the palette (PLTE with tRNS alpha), gAMA, sRGB.
struct PngInfo {
  bool palette = false;
  std::vector<std::array<float, 4>> entries;
  double file_gamma = 0;
};

PngInfo png_info(const std::vector<unsigned char>& b) {
  PngInfo info;
  bool srgb = false;
  size_t pos = 8;
  while (pos + 12 <= b.size()) {
    const uint32_t len = be32(&b[pos]);
    if (len > b.size() - pos - 12) break;
    const unsigned char* type = &b[pos + 4];
    const unsigned char* data = &b[pos + 8];
    if (!std::memcmp(type, "IHDR", 4) && len >= 10) info.palette = data[9] == 3;
    if (!std::memcmp(type, "PLTE", 4))
      for (uint32_t i = 0; i + 3 <= len; i += 3)
        info.entries.push_back({data[i] / 255.f, data[i + 1] / 255.f, data[i + 2] / 255.f, 1.f});
    if (!std::memcmp(type, "tRNS", 4) && info.palette)
      for (uint32_t i = 0; i < len && i < info.entries.size(); ++i) info.entries[i][3] = data[i] / 255.f;
    if (!std::memcmp(type, "gAMA", 4) && len == 4 && be32(data) > 0) info.file_gamma = 100000.0 / be32(data);
    if (!std::memcmp(type, "sRGB", 4)) srgb = true;
    if (!std::memcmp(type, "IEND", 4)) break;
    pos += 12 + len;
  }
  if (srgb) info.file_gamma = 0;  // the sRGB chunk overrides gAMA (PNG specification)
  return info;
}

// A GIF's global colour table (local tables are not looked at: their pixels find no index).
std::vector<std::array<float, 4>> gif_palette(const std::vector<unsigned char>& b) {
  std::vector<std::array<float, 4>> out;
  if (b.size() < 13 || !(b[10] & 0x80)) return out;
  const size_t n = size_t(1) << ((b[10] & 7) + 1);
  for (size_t i = 0; i < n && 13 + 3 * i + 3 <= b.size(); ++i)
    out.push_back({b[13 + 3 * i] / 255.f, b[14 + 3 * i] / 255.f, b[15 + 3 * i] / 255.f, 1.f});
  return out;
}

// Each pixel's palette index: the first entry with its colour (stb_image expands palettes).
void find_indices(ImageFileData& img, const std::vector<std::array<float, 4>>& palette, bool match_alpha) {
  if (palette.empty()) return;
  img.palette_size = static_cast<int>(palette.size());
  const size_t n = static_cast<size_t>(img.width) * static_cast<size_t>(img.height);
  img.index.assign(n, 0);
  size_t last = 0;
  for (size_t i = 0; i < n; ++i) {
    const float* px = &img.rgba[4 * i];
    auto same = [&](size_t k) {
      const auto& e = palette[k];
      return std::fabs(e[0] - px[0]) < 1e-4f && std::fabs(e[1] - px[1]) < 1e-4f && std::fabs(e[2] - px[2]) < 1e-4f &&
             (!match_alpha || std::fabs(e[3] - px[3]) < 1e-4f);
    };
    if (!same(last))
      for (size_t k = 0; k < palette.size(); ++k)
        if (same(k)) {
          last = k;
          break;
        }
    img.index[i] = same(last) ? static_cast<uint16_t>(last) : 0;
  }
}

ImageFileData read_with_stb(const std::vector<unsigned char>& b) {
  const int len = static_cast<int>(b.size());
  int w = 0, h = 0, comp = 0;
  // A PNG's size is checked from its header first: stb_image refuses a huge one only as an
  // "unknown image type".
  if (b.size() >= 24 && !std::memcmp(b.data(), "\x89PNG\r\n\x1a\n", 8) && !std::memcmp(&b[12], "IHDR", 4))
    check_dimensions(be32(&b[16]), be32(&b[20]));
  if (!stbi_info_from_memory(b.data(), len, &w, &h, &comp))
    throw ImageFileError(std::string("not a readable image (") + stbi_failure_reason() + ")");
  check_dimensions(w, h);
  ImageFileData img;
  img.width = w;
  img.height = h;
  img.has_alpha = comp == 2 || comp == 4;
  img.gray = comp <= 2;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h) * 4;
  img.rgba.resize(n);
  auto fail = [] { return ImageFileError(std::string("the image data is damaged (") + stbi_failure_reason() + ")"); };
  if (stbi_is_hdr_from_memory(b.data(), len)) {
    std::unique_ptr<float, void (*)(void*)> px(stbi_loadf_from_memory(b.data(), len, &w, &h, &comp, 4), &stbi_image_free);
    if (!px) throw fail();
    std::copy(px.get(), px.get() + n, img.rgba.begin());
    img.linear = true;
  } else if (stbi_is_16_bit_from_memory(b.data(), len)) {
    std::unique_ptr<uint16_t, void (*)(void*)> px(stbi_load_16_from_memory(b.data(), len, &w, &h, &comp, 4), &stbi_image_free);
    if (!px) throw fail();
    for (size_t i = 0; i < n; ++i) img.rgba[i] = px.get()[i] / 65535.f;
  } else {
    std::unique_ptr<unsigned char, void (*)(void*)> px(stbi_load_from_memory(b.data(), len, &w, &h, &comp, 4), &stbi_image_free);
    if (!px) throw fail();
    for (size_t i = 0; i < n; ++i) img.rgba[i] = px.get()[i] / 255.f;
  }
  if (b.size() >= 8 && !std::memcmp(b.data(), "\x89PNG", 4)) {
    const PngInfo info = png_info(b);
    img.file_gamma = info.file_gamma;
    if (info.palette) find_indices(img, info.entries, true);
  } else if (b.size() >= 6 && !std::memcmp(b.data(), "GIF", 3)) {
    find_indices(img, gif_palette(b), false);
  }
  return img;
}

// Plain (ASCII) PGM and PPM, P2 and P3, which stb_image does not read.
ImageFileData read_plain_pnm(const std::vector<unsigned char>& b) {
  size_t pos = 2;
  auto number = [&]() -> int64_t {
    for (;;) {
      while (pos < b.size() && std::isspace(b[pos])) ++pos;
      if (pos < b.size() && b[pos] == '#') {
        while (pos < b.size() && b[pos] != '\n') ++pos;
        continue;
      }
      break;
    }
    if (pos >= b.size() || !std::isdigit(b[pos])) throw ImageFileError("the plain PNM data ends early or is not a number");
    int64_t v = 0;
    while (pos < b.size() && std::isdigit(b[pos])) {
      v = v * 10 + (b[pos++] - '0');
      if (v > std::numeric_limits<int32_t>::max()) throw ImageFileError("a number in the plain PNM file is too large");
    }
    return v;
  };
  const bool color = b[1] == '3';
  const int64_t w = number(), h = number();
  check_dimensions(w, h);
  const int64_t maxval = number();
  if (maxval <= 0 || maxval > 65535) throw ImageFileError("the PNM maximum value must be 1 to 65535");
  ImageFileData img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.gray = !color;
  const size_t n = static_cast<size_t>(w * h);
  img.rgba.resize(4 * n);
  for (size_t i = 0; i < n; ++i) {
    float c[3];
    for (int k = 0; k < (color ? 3 : 1); ++k) c[k] = static_cast<float>(std::min(number(), maxval)) / float(maxval);
    if (!color) c[1] = c[2] = c[0];
    img.rgba[4 * i] = c[0], img.rgba[4 * i + 1] = c[1], img.rgba[4 * i + 2] = c[2], img.rgba[4 * i + 3] = 1;
  }
  return img;
}

ImageFileData read_exr(const std::string& path) {
  try {
    Imf::RgbaInputFile file(path.c_str());
    const Imath::Box2i dw = file.dataWindow();
    const int64_t w = int64_t(dw.max.x) - dw.min.x + 1, h = int64_t(dw.max.y) - dw.min.y + 1;
    check_dimensions(w, h);
    Imf::Array2D<Imf::Rgba> px(h, w);
    file.setFrameBuffer(&px[0][0] - dw.min.x - dw.min.y * w, 1, static_cast<size_t>(w));
    file.readPixels(dw.min.y, dw.max.y);
    ImageFileData img;
    img.width = static_cast<int>(w);
    img.height = static_cast<int>(h);
    img.linear = true;
    img.has_alpha = (file.channels() & Imf::WRITE_A) != 0;
    img.rgba.resize(static_cast<size_t>(4 * w * h));
    for (int64_t y = 0; y < h; ++y)
      for (int64_t x = 0; x < w; ++x) {
        const Imf::Rgba& p = px[y][x];
        float* o = &img.rgba[static_cast<size_t>(4 * (y * w + x))];
        const float a = img.has_alpha ? float(p.a) : 1.f;
        // OpenEXR stores associated (premultiplied) alpha; the image is kept straight.
        const float un = a > 0 ? 1.f / a : 1.f;
        o[0] = float(p.r) * un, o[1] = float(p.g) * un, o[2] = float(p.b) * un, o[3] = a;
      }
    return img;
  } catch (const ImageFileError&) {
    throw;
  } catch (const std::exception& e) {
    throw ImageFileError(std::string("not a readable OpenEXR image (") + e.what() + ")");
  }
}

}  // namespace

bool image_format_keyword(const std::string& word, ImageFormat& out) {
  for (const FormatName& f : kFormats)
    if (word == f.word) {
      out = f.format;
      return true;
    }
  return false;
}

const char* image_format_name(ImageFormat f) {
  for (const FormatName& n : kFormats)
    if (n.format == f) return n.word;
  return "image";
}

ImageFormat image_format_of_name(const std::string& name) {
  const size_t dot = name.rfind('.');
  if (dot == std::string::npos) return ImageFormat::Unknown;
  std::string ext = name.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "jpg") return ImageFormat::Jpeg;
  if (ext == "tif") return ImageFormat::Tiff;
  ImageFormat f = ImageFormat::Unknown;
  return image_format_keyword(ext, f) ? f : ImageFormat::Unknown;
}

ImageFileData read_image_file(const std::string& path, ImageFormat format) {
  if (format == ImageFormat::Iff || format == ImageFormat::Tiff || format == ImageFormat::Sys)
    throw ImageFileError(std::string("the '") + image_format_name(format) + "' image format is not supported (use png, jpeg, tga, gif, ppm, pgm, hdr or exr)");
  const std::vector<unsigned char> b = read_bytes(path);
  if (b.size() >= 4 && b[0] == 0x76 && b[1] == 0x2f && b[2] == 0x31 && b[3] == 0x01) return read_exr(path);
  if (b.size() >= 2 && b[0] == 'P' && (b[1] == '2' || b[1] == '3')) return read_plain_pnm(b);
  return read_with_stb(b);
}

}  // namespace pss
