// A rendered frame in linear light, with optional per-pixel layers (AOVs).
#pragma once

#include <string>
#include <vector>

#include "core/math.h"

namespace pss {

struct Image {
  int width = 0, height = 0;
  std::vector<RGB> color;     // linear, row-major from the top-left
  std::vector<float> alpha;   // 1 everywhere unless a background is transparent
  std::vector<float> depth;   // distance along the camera ray to the first hit (inf: none); optional
  std::vector<Vec3> normal;   // world-space unit normal at the first hit (0: none); optional

  Image() = default;
  Image(int w, int h) : width(w), height(h), color(size_t(w) * size_t(h), RGB::Zero()), alpha(size_t(w) * size_t(h), 1.0f) {}
  size_t index(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }
};

// How rendered values become 8-bit output values, as in POV-Ray 3.7. POV-Ray takes the
// rendered value v in its working space (assumed_gamma G), converts it to linear light v^G
// and writes the sRGB encoding of that. A legacy scene without assumed_gamma writes v as is.
struct OutputGamma {
  bool raw = false;            // legacy: no gamma correction at all
  double working_gamma = 1.0;  // assumed_gamma
};

struct GlobalSettings;
OutputGamma output_gamma_for(const GlobalSettings& globals);

// 8-bit value of a linear component: clip to [0,1], encode, floor(v*255+0.5).
unsigned char encode_8bit(double linear, const OutputGamma& g);

// Writers go through write_file_whole (core/file_output.h): a file is whole or absent, and
// an existing one is untouched on failure. Both throw std::runtime_error naming the file.
void write_png(const std::string& path, const Image& img, const OutputGamma& g);
// Half-float RGBA (linear); depth adds a Z layer and normal adds N.X/N.Y/N.Z when present.
void write_exr(const std::string& path, const Image& img, bool with_depth, bool with_normal);

}  // namespace pss
