// PNG (stb_image_write) and OpenEXR writers; both write to a temporary file in the target's
// folder and rename it into place, so an output file is either complete or absent.
#include <stb_image_write.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <half.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

#include "core/image.h"
#include "core/scene.h"

namespace pss {

OutputGamma output_gamma_for(const GlobalSettings& globals) {
  return {globals.legacy_gamma, globals.assumed_gamma};
}

namespace {

double srgb_encode(double v) {
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

std::string temporary_name(const std::string& path) {
  return path + ".tmp" + std::to_string(static_cast<long>(::getpid()));
}

void commit_file(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot write: " + ec.message());
  }
}

}  // namespace

unsigned char encode_8bit(double value, const OutputGamma& g) {
  if (!(value > 0)) value = 0;  // also maps NaN to 0
  if (value > 1) value = 1;
  if (!g.raw) {
    if (g.working_gamma != 1.0) value = std::pow(value, g.working_gamma);
    value = srgb_encode(value);
  }
  return static_cast<unsigned char>(std::floor(value * 255.0 + 0.5));
}

void write_png(const std::string& path, const Image& img, const OutputGamma& g) {
  std::vector<unsigned char> bytes(size_t(img.width) * size_t(img.height) * 3);
  for (size_t i = 0; i < img.color.size(); ++i)
    for (int c = 0; c < 3; ++c) bytes[3 * i + size_t(c)] = encode_8bit(img.color[i][c], g);
  const std::string tmp = temporary_name(path);
  if (!stbi_write_png(tmp.c_str(), img.width, img.height, 3, bytes.data(), img.width * 3)) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot write PNG file");
  }
  commit_file(tmp, path);
}

void write_exr(const std::string& path, const Image& img, bool with_depth, bool with_normal) {
  const size_t n = size_t(img.width) * size_t(img.height);
  std::vector<half> r(n), gch(n), b(n), a(n), nx, ny, nz;
  std::vector<float> z;
  for (size_t i = 0; i < n; ++i) {
    r[i] = half(float(img.color[i][0]));
    gch[i] = half(float(img.color[i][1]));
    b[i] = half(float(img.color[i][2]));
    a[i] = half(i < img.alpha.size() ? img.alpha[i] : 1.0f);
  }
  Imf::Header header(img.width, img.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  header.channels().insert("R", Imf::Channel(Imf::HALF));
  header.channels().insert("G", Imf::Channel(Imf::HALF));
  header.channels().insert("B", Imf::Channel(Imf::HALF));
  header.channels().insert("A", Imf::Channel(Imf::HALF));
  Imf::FrameBuffer fb;
  const size_t hs = sizeof(half), row_h = hs * size_t(img.width);
  auto slice_h = [&](std::vector<half>& v) { return Imf::Slice(Imf::HALF, reinterpret_cast<char*>(v.data()), hs, row_h); };
  fb.insert("R", slice_h(r));
  fb.insert("G", slice_h(gch));
  fb.insert("B", slice_h(b));
  fb.insert("A", slice_h(a));
  if (with_depth && img.depth.size() == n) {
    z = img.depth;
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    fb.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(z.data()), sizeof(float), sizeof(float) * size_t(img.width)));
  }
  if (with_normal && img.normal.size() == n) {
    nx.resize(n);
    ny.resize(n);
    nz.resize(n);
    for (size_t i = 0; i < n; ++i) {
      nx[i] = half(float(img.normal[i].x()));
      ny[i] = half(float(img.normal[i].y()));
      nz[i] = half(float(img.normal[i].z()));
    }
    header.channels().insert("N.X", Imf::Channel(Imf::HALF));
    header.channels().insert("N.Y", Imf::Channel(Imf::HALF));
    header.channels().insert("N.Z", Imf::Channel(Imf::HALF));
    fb.insert("N.X", slice_h(nx));
    fb.insert("N.Y", slice_h(ny));
    fb.insert("N.Z", slice_h(nz));
  }
  const std::string tmp = temporary_name(path);
  try {
    Imf::OutputFile file(tmp.c_str(), header);
    file.setFrameBuffer(fb);
    file.writePixels(img.height);
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot write OpenEXR file: " + e.what());
  }
  commit_file(tmp, path);
}

}  // namespace pss
