#include "core/texture/image_map.h"

#include <algorithm>
#include <cmath>

namespace pss {

namespace {

double srgb_to_linear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

double decode(double v, const ImageGamma& g) {
  switch (g.kind) {
    case ImageGamma::Kind::None: return v;
    case ImageGamma::Kind::Linear: break;
    case ImageGamma::Kind::Srgb: v = srgb_to_linear(std::clamp(v, 0.0, 1.0)); break;
    case ImageGamma::Kind::Power: v = std::pow(std::max(v, 0.0), g.gamma); break;
  }
  return g.working_gamma == 1 ? v : std::pow(std::max(v, 0.0), 1 / g.working_gamma);
}

// POV-Ray's Greyscale(): the weights of its bump maps and image patterns.
double grey(const RGB& c) { return 0.297 * c[0] + 0.589 * c[1] + 0.114 * c[2]; }

}  // namespace

ImageMap::ImageMap(const ImageFileData& file, const ImageMapOptions& o)
    : width_(file.width), height_(file.height), map_type_(o.map_type), interpolate_(o.interpolate), once_(o.once) {
  const size_t n = static_cast<size_t>(width_) * static_cast<size_t>(height_);
  colors_.resize(n);
  values_.resize(n);
  for (int row = 0; row < height_; ++row)
    for (int col = 0; col < width_; ++col) {
      const size_t src = static_cast<size_t>(row) * static_cast<size_t>(width_) + static_cast<size_t>(col);
      const size_t dst = at(col, height_ - 1 - row);
      const float* px = &file.rgba[4 * src];
      Color c;
      for (int k = 0; k < 3; ++k) c.rgb[k] = decode(px[k], o.gamma);
      const double alpha = file.has_alpha ? px[3] : 1.0;
      c.filter = o.filter_all;
      c.transmit = file.has_alpha && !o.transmit_all_given ? 1 - alpha : o.transmit_all;
      const int index = file.index.empty() ? -1 : file.index[src];
      if (index >= 0) {
        if (auto f = o.filter.find(index); f != o.filter.end()) c.filter = f->second;
        if (auto t = o.transmit.find(index); t != o.transmit.end()) c.transmit = t->second;
      }
      colors_[dst] = c;
      // Bump maps and image patterns see an image with an alpha channel over black, unless
      // they use it; a palette's transparency does not count (measured: a palette PNG with
      // tRNS bumps as the same PNG without).
      double v = grey(file.index.empty() ? RGB(c.rgb * alpha) : c.rgb);
      if (o.use == ImageMapOptions::Use::Alpha) v = file.has_alpha ? 1 - alpha : c.rgb[0];
      v = std::clamp(v, 0.0, 1.0);
      // bump_map use_index: the index itself is the height (measured: bump_size 0.01 over
      // indices two apart tilts the normal by 0.01, not 0.01 / 255).
      if (o.use == ImageMapOptions::Use::Index && index >= 0) v = index;
      // Material: a palette index is stored as -(index + 1), so that material_map can tell it
      // from a red value (the two wrap differently past the last texture) and interpolation
      // still mixes indices linearly (an image has a palette everywhere or nowhere).
      if (o.use == ImageMapOptions::Use::Material) v = index >= 0 ? -(index + 1.0) : std::round(std::clamp(px[0], 0.0f, 1.0f) * 255);
      values_[dst] = static_cast<float>(v);
      if (c.filter != 0 || c.transmit != 0) clear_anywhere_ = true;
    }
  if (once_) clear_anywhere_ = true;
}

size_t ImageMap::at(int ix, int iy) const {
  if (once_) {
    ix = std::clamp(ix, 0, width_ - 1);
    iy = std::clamp(iy, 0, height_ - 1);
  } else {
    ix %= width_;
    iy %= height_;
    if (ix < 0) ix += width_;
    if (iy < 0) iy += height_;
  }
  return static_cast<size_t>(iy) * static_cast<size_t>(width_) + static_cast<size_t>(ix);
}

bool ImageMap::image_coords(const Vec3& p, double& x, double& y) const {
  double u = p.x(), v = p.y();
  switch (map_type_) {
    case 1: {  // spherical: v from the -y pole to the +y pole, u around y from +x
      const double len = p.norm();
      if (len == 0) return false;
      v = 0.5 + std::asin(std::clamp(p.y() / len, -1.0, 1.0)) / kPi;
      u = angle_around_y(p.x(), p.z());
      break;
    }
    case 2:  // cylindrical: u around y, v = y
      u = angle_around_y(p.x(), p.z());
      break;
    case 5: {  // torus of major radius 1: u around y, v around the tube from its inner side
      const double r = std::sqrt(p.x() * p.x() + p.z() * p.z()) - 1;  // (measured)
      u = angle_around_y(p.x(), p.z());
      v = 0.5 + std::atan2(p.y(), r) / (2 * kPi);
      break;
    }
    default:
      break;
  }
  if (!std::isfinite(u) || !std::isfinite(v)) return false;
  if (once_ && map_type_ != 1) {
    if (u < 0 || u > 1 || v < 0 || v > 1) return false;
  } else {
    u -= std::floor(u);
    v -= std::floor(v);
  }
  x = u * width_;
  y = v * height_;
  return true;
}

// Nearest pixel, or the four around the point: bilinear between their centres, or POV-Ray's
// normalized distance (weights 1 / squared distance to each centre; measured on its renders).
template <class T, class Get>
T ImageMap::sample(double x, double y, Get get) const {
  if (interpolate_ != 2 && interpolate_ != 3 && interpolate_ != 4)
    return get(at(static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y))));
  const double fx = x - 0.5, fy = y - 0.5;
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  const double tx = fx - x0, ty = fy - y0;
  double w[4];
  if (interpolate_ == 4) {
    const double d[4] = {tx * tx + ty * ty, (1 - tx) * (1 - tx) + ty * ty, tx * tx + (1 - ty) * (1 - ty),
                         (1 - tx) * (1 - tx) + (1 - ty) * (1 - ty)};
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
      if (d[k] == 0) {
        for (int j = 0; j < 4; ++j) w[j] = j == k;
        sum = 1;
        break;
      }
      w[k] = 1 / d[k];
      sum += w[k];
    }
    for (double& wk : w) wk /= sum;
  } else {
    w[0] = (1 - tx) * (1 - ty), w[1] = tx * (1 - ty), w[2] = (1 - tx) * ty, w[3] = tx * ty;
  }
  const T c0 = get(at(x0, y0)), c1 = get(at(x0 + 1, y0)), c2 = get(at(x0, y0 + 1)), c3 = get(at(x0 + 1, y0 + 1));
  return c0 * w[0] + c1 * w[1] + c2 * w[2] + c3 * w[3];
}

namespace {
// Colour arithmetic for sample(): a weighted sum of all five channels.
struct Weighted {
  Color c;
  Weighted operator*(double w) const { return {{c.rgb * w, c.filter * w, c.transmit * w}}; }
  Weighted operator+(const Weighted& o) const { return {{c.rgb + o.c.rgb, c.filter + o.c.filter, c.transmit + o.c.transmit}}; }
};
}  // namespace

Color ImageMap::color_at(double x, double y) const {
  return sample<Weighted>(x, y, [&](size_t i) { return Weighted{colors_[i]}; }).c;
}

double ImageMap::value_at(double x, double y) const {
  return sample<double>(x, y, [&](size_t i) { return static_cast<double>(values_[i]); });
}

Color ImageMap::lookup(const Vec3& p) const {
  double x, y;
  if (!image_coords(p, x, y)) return {RGB::Ones(), 0, 1};
  return color_at(x, y);
}

double ImageMap::value(const Vec3& p) const {
  double x, y;
  return image_coords(p, x, y) ? std::clamp(value_at(x, y), 0.0, 1.0) : 0.0;
}

}  // namespace pss
