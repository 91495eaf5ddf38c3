// density_file df3 "file" (r3_4 "Density File Pattern"): a voxel grid over the unit cube,
// 0 outside it; interpolate 0 (nearest voxel), 1 (trilinear), 2 (tricubic). The file is read
// once, when the pattern is made, and checked: a header of three big-endian 16-bit sizes,
// then x*y*z voxels of 1, 2 or 4 bytes (the width follows from the file's length).
#include <cmath>
#include <cstdint>
#include <fstream>
#include <vector>

#include "core/texture/patterns/patterns.h"

namespace pss {
namespace {

// The largest grid accepted: 256 million voxels (1 GiB of floats) would be a hostile file.
constexpr uint64_t kMaxVoxels = uint64_t(1) << 26;

class DensityFile final : public PatternFunction {
 public:
  DensityFile(int nx, int ny, int nz, std::vector<float> v, int interpolate)
      : n_{nx, ny, nz}, v_(std::move(v)), interp_(interpolate) {}
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    for (int k = 0; k < 3; ++k)
      if (!(p[k] >= 0 && p[k] <= 1)) return 0;
    if (interp_ == 0) {
      int i[3];
      for (int k = 0; k < 3; ++k) i[k] = std::min(n_[k] - 1, int(p[k] * n_[k]));
      return at(i[0], i[1], i[2]);
    }
    if (interp_ == 1) return trilinear(p);
    return tricubic(p);
  }

 private:
  double at(int x, int y, int z) const {
    x = std::clamp(x, 0, n_[0] - 1), y = std::clamp(y, 0, n_[1] - 1), z = std::clamp(z, 0, n_[2] - 1);
    return v_[(size_t(z) * size_t(n_[1]) + size_t(y)) * size_t(n_[0]) + size_t(x)];
  }
  // Voxel centres at (i + 0.5) / n.
  double trilinear(const Vec3& p) const {
    int i0[3];
    double f[3];
    for (int k = 0; k < 3; ++k) {
      const double g = p[k] * n_[k] - 0.5;
      i0[k] = int(std::floor(g));
      f[k] = g - i0[k];
    }
    double sum = 0;
    for (int c = 0; c < 8; ++c) {
      const int dx = c & 1, dy = (c >> 1) & 1, dz = c >> 2;
      const double w = (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]);
      sum += w * at(i0[0] + dx, i0[1] + dy, i0[2] + dz);
    }
    return sum;
  }
  // Catmull-Rom in each axis over the 4x4x4 voxels around p, clamped to [0,1].
  double tricubic(const Vec3& p) const {
    int i0[3];
    double w[3][4];
    for (int k = 0; k < 3; ++k) {
      const double g = p[k] * n_[k] - 0.5;
      i0[k] = int(std::floor(g));
      const double t = g - i0[k], t2 = t * t, t3 = t2 * t;
      w[k][0] = 0.5 * (-t3 + 2 * t2 - t);
      w[k][1] = 0.5 * (3 * t3 - 5 * t2 + 2);
      w[k][2] = 0.5 * (-3 * t3 + 4 * t2 + t);
      w[k][3] = 0.5 * (t3 - t2);
    }
    double sum = 0;
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        for (int c = 0; c < 4; ++c)
          sum += w[0][a] * w[1][b] * w[2][c] * at(i0[0] + a - 1, i0[1] + b - 1, i0[2] + c - 1);
    return std::clamp(sum, 0.0, 1.0);
  }

  int n_[3];
  std::vector<float> v_;
  int interp_;
};

std::vector<unsigned char> read_all(const std::string& path, const std::string& shown) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PatternError("cannot open density file \"" + shown + "\"");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 6) throw PatternError("density file \"" + shown + "\" is too short for a df3 header");
  if (uint64_t(size) > 6 + kMaxVoxels * 4) throw PatternError("density file \"" + shown + "\" is too large");
  in.seekg(0);
  std::vector<unsigned char> bytes(static_cast<size_t>(size));
  if (!in.read(reinterpret_cast<char*>(bytes.data()), size))
    throw PatternError("cannot read density file \"" + shown + "\"");
  return bytes;
}

}  // namespace

std::shared_ptr<const PatternFunction> make_density_file(const PatternArgs& a) {
  if (a.has("format") && a.word("format") != "df3") throw PatternError("density_file supports only df3");
  const std::string shown = a.word("file");
  if (shown.empty()) throw PatternError("density_file needs a file name");
  const std::vector<unsigned char> b = read_all(a.resolve_path(shown), shown);
  const int nx = b[0] << 8 | b[1], ny = b[2] << 8 | b[3], nz = b[4] << 8 | b[5];
  const uint64_t voxels = uint64_t(nx) * uint64_t(ny) * uint64_t(nz);
  if (voxels == 0) throw PatternError("density file \"" + shown + "\" has a zero size");
  if (voxels > kMaxVoxels) throw PatternError("density file \"" + shown + "\" has too many voxels");
  const uint64_t data = b.size() - 6;
  const uint64_t width = data / voxels;
  if (data % voxels != 0 || (width != 1 && width != 2 && width != 4))
    throw PatternError("density file \"" + shown + "\" is truncated or not df3: " + std::to_string(data) +
                       " data bytes for " + std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz) +
                       " voxels");
  std::vector<float> v(voxels);
  const double max = width == 1 ? 255.0 : width == 2 ? 65535.0 : 4294967295.0;
  for (uint64_t i = 0; i < voxels; ++i) {
    uint64_t x = 0;
    for (uint64_t k = 0; k < width; ++k) x = x << 8 | b[6 + i * width + k];
    v[i] = float(double(x) / max);
  }
  const int interp = int(a.number("interpolate", 0));
  if (interp < 0 || interp > 2) throw PatternError("density_file interpolate must be 0, 1 or 2");
  return std::make_shared<DensityFile>(nx, ny, nz, std::move(v), interp);
}

}  // namespace pss
