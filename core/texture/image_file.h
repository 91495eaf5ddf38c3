// Reading the image files image_map, bump_map and image_pattern use: PNG, JPEG, TGA, GIF,
// PPM/PGM (binary P5/P6 and plain P2/P3) and Radiance HDR through stb_image, OpenEXR
// through OpenEXR. The file is decoded whole; hostile files (truncated, absurd dimensions,
// not an image) are refused with an ImageFileError, never a crash.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pss {

struct ImageFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// POV-Ray's BITMAP_TYPE keywords. Unknown: no keyword written (the type is guessed from the
// file name's extension, as POV-Ray 3.7 does, and the content decides anyway).
enum class ImageFormat { Unknown, Png, Jpeg, Tga, Gif, Ppm, Pgm, Hdr, Exr, Iff, Tiff, Sys };

// The keyword's format, or false when `word` is not a BITMAP_TYPE keyword.
bool image_format_keyword(const std::string& word, ImageFormat& out);
// The format of a file name's extension (.png, .jpg, .jpeg, ...); Unknown when none fits.
ImageFormat image_format_of_name(const std::string& name);
const char* image_format_name(ImageFormat f);

// The largest image accepted: each side and the pixel count (the decoded image is held as
// floats, 16 bytes a pixel).
constexpr int kMaxImageSide = 32768;
constexpr int64_t kMaxImagePixels = int64_t(1) << 25;

struct ImageFileData {
  int width = 0, height = 0;
  // width * height RGBA quadruples, row 0 at the top, as stored in the file: 8- and 16-bit
  // values scaled to [0,1] (still encoded by the file's gamma), HDR and EXR values linear
  // (any magnitude). Alpha is straight (not premultiplied); 1 where the file has none.
  std::vector<float> rgba;
  bool has_alpha = false;
  bool linear = false;  // HDR, EXR: linear light, no gamma to decode
  bool gray = false;    // one grey channel (PGM, grey PNG)
  // Palette images (PNG colour type 3, GIF): each pixel's palette index, and the palette
  // size; empty when the file has no palette.
  std::vector<uint16_t> index;
  int palette_size = 0;
  // The gamma the file says it is encoded with (PNG gAMA: the decoding exponent, e.g. 2.2);
  // 0: sRGB (the default for files that do not say, and PNG's sRGB chunk).
  double file_gamma = 0;
};

// Reads and decodes `path`. `format` is what the scene says (Unknown: guessed); a file whose
// content is another supported format is still read (POV-Ray fails on it; reading it does no
// harm). Iff, Tiff and Sys are refused as unsupported.
ImageFileData read_image_file(const std::string& path, ImageFormat format);

}  // namespace pss
