// PNG (stb_image_write) and OpenEXR writers. Both encode in memory and hand the bytes to
// write_file_whole, which checks every step of the write, so a full disk or a file-size
// limit is an error and an output file is either complete or absent.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>
#include <half.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "core/file_output.h"
#include "core/image.h"
#include "core/scene.h"

// Defined in libstb but declared by stb_image_write.h only in its implementation part.
extern "C" unsigned char* stbi_write_png_to_mem(const unsigned char* pixels, int stride_bytes, int x, int y,
                                                 int n, int* out_len);

namespace pss {

OutputGamma output_gamma_for(const GlobalSettings& globals) {
  return {globals.legacy_gamma, globals.assumed_gamma};
}

namespace {

double srgb_encode(double v) {
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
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
  int size = 0;
  const std::unique_ptr<unsigned char, decltype(&std::free)> png(
      stbi_write_png_to_mem(bytes.data(), img.width * 3, img.width, img.height, 3, &size), &std::free);
  if (!png) throw std::runtime_error(path + ": cannot encode PNG (out of memory)");
  write_file_whole(path, std::string_view(reinterpret_cast<const char*>(png.get()), size_t(size)));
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
  Imf::StdOSStream stream;
  try {
    Imf::OutputFile file(stream, header);
    file.setFrameBuffer(fb);
    file.writePixels(img.height);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": cannot encode OpenEXR: " + e.what());
  }
  write_file_whole(path, stream.str());
}

}  // namespace pss
