// An image used as a pigment (image_map), a normal (bump_map) or a pattern (image_pattern):
// the pixels, how they are projected onto pattern space (map_type), interpolated and repeated,
// as POV-Ray 3.7 does (r3_4 "Bitmap Modifiers"; offsets and weights measured on its renders).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/color.h"
#include "core/math.h"
#include "core/texture/image_file.h"

namespace pss {

// How a file's stored values become the values a scene computes with.
struct ImageGamma {
  enum class Kind { None, Linear, Srgb, Power };
  Kind kind = Kind::None;  // None: the stored values as they are; Linear: linear light
  double gamma = 1;        // Power: linear = stored^gamma
  double working_gamma = 1;  // assumed_gamma: linear light is raised to 1/working_gamma
};

// What a scene's image block says besides the file.
struct ImageMapOptions {
  int map_type = 0;     // 0 planar, 1 spherical, 2 cylindrical, 5 torus
  int interpolate = 0;  // 0 none, 2 bilinear, 4 normalized distance (3, bicubic, is taken as 2)
  bool once = false;
  // Material: material_map's texture number, the palette index (the 8-bit red value when
  // the image has no palette).
  enum class Use { Color, Index, Alpha, Material };
  Use use = Use::Color;  // bump_map, image_pattern: what the value is
  ImageGamma gamma;
  double filter_all = 0, transmit_all = 0;
  bool transmit_all_given = false;
  std::map<int, double> filter, transmit;  // per palette index
};

class ImageMap {
 public:
  ImageMap(const ImageFileData& file, const ImageMapOptions& options);

  int width() const { return width_; }
  int height() const { return height_; }
  bool once() const { return once_; }
  bool clear_anywhere() const { return clear_anywhere_; }

  // The projection (map_pos): a pattern-space point to image coordinates, x to the right
  // and y up in pixel units (pixel (i, j) from the bottom left covers [i, i+1) x [j, j+1)).
  // False where the point is off the image (once, or the centre of a spherical map).
  bool image_coords(const Vec3& p, double& x, double& y) const;
  // The colour (filter, transmit) and the value (bump_map / image_pattern) at image
  // coordinates, interpolated as the scene says.
  Color color_at(double x, double y) const;
  double value_at(double x, double y) const;

  // image_map: the colour at a pattern-space point; off the image, clear (white, transmit 1).
  Color lookup(const Vec3& p) const;
  // image_pattern: the value in [0,1]; off the image 0.
  double value(const Vec3& p) const;

 private:
  int width_ = 0, height_ = 0;
  int map_type_ = 0, interpolate_ = 0;
  bool once_ = false;
  bool clear_anywhere_ = false;
  std::vector<Color> colors_;  // row 0 at the bottom
  std::vector<float> values_;  // row 0 at the bottom; in [0,1], or the palette index (use_index)

  size_t at(int ix, int iy) const;  // wraps, or clamps when once
  template <class T, class Get>
  T sample(double x, double y, Get get) const;
};

}  // namespace pss
