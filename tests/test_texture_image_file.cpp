// Image files (core/texture/image_file.h) in every format we read, and the image map's
// projections and interpolations (core/texture/image_map.h) against values measured on
// POV-Ray 3.7 renders.
#include <doctest/doctest.h>

#include <stb_image_write.h>

#include <cstdio>
#include <fstream>

#include "core/image.h"
#include "core/texture/image_file.h"
#include "core/texture/image_map.h"
#include "tests/test_support.h"

using namespace pss;

namespace {

std::string write_bytes(const std::string& name, const std::string& bytes) {
  const std::string path = test::temp_path(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string error_reading(const std::string& path, ImageFormat f = ImageFormat::Unknown) {
  try {
    read_image_file(path, f);
  } catch (const ImageFileError& e) {
    return e.what();
  }
  return {};
}

// The 2x2 test picture: red, green / blue, white (rows top first).
const unsigned char kQuad[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};

// Appends one RGBA pixel (push_back: GCC 12 warns falsely on insert of a braced list).
void add_pixel(ImageFileData& img, float r, float g, float b, float a = 1) {
  img.rgba.push_back(r);
  img.rgba.push_back(g);
  img.rgba.push_back(b);
  img.rgba.push_back(a);
}

void check_quad(const ImageFileData& img, float tolerance = 0) {
  REQUIRE(img.width == 2);
  REQUIRE(img.height == 2);
  for (int i = 0; i < 4; ++i)
    for (int c = 0; c < 3; ++c) CHECK(std::abs(img.rgba[4 * i + c] - kQuad[3 * i + c] / 255.f) <= tolerance);
}

}  // namespace

TEST_CASE("image files: PNG, TGA, JPEG, HDR through stb_image") {
  const std::string png = test::temp_path("quad.png"), tga = test::temp_path("quad.tga");
  const std::string jpg = test::temp_path("quad.jpg"), hdr = test::temp_path("quad.hdr");
  REQUIRE(stbi_write_png(png.c_str(), 2, 2, 3, kQuad, 6));
  REQUIRE(stbi_write_tga(tga.c_str(), 2, 2, 3, kQuad));
  REQUIRE(stbi_write_jpg(jpg.c_str(), 2, 2, 3, kQuad, 100));
  const float hdr_px[] = {2.0f, 0, 0, 0, 1, 0, 0, 0, 1, 0.5f, 0.5f, 0.5f};
  REQUIRE(stbi_write_hdr(hdr.c_str(), 2, 2, 3, hdr_px));
  check_quad(read_image_file(png, ImageFormat::Png));
  check_quad(read_image_file(tga, ImageFormat::Tga));
  check_quad(read_image_file(jpg, ImageFormat::Jpeg), 0.12f);  // JPEG is lossy
  const ImageFileData h = read_image_file(hdr, ImageFormat::Hdr);
  CHECK(h.linear);
  CHECK(h.rgba[0] == doctest::Approx(2.0).epsilon(0.01));  // above 1: linear light kept
  CHECK(h.rgba[12] == doctest::Approx(0.5).epsilon(0.01));
  const ImageFileData p = read_image_file(png, ImageFormat::Png);
  CHECK_FALSE(p.linear);
  CHECK_FALSE(p.has_alpha);
  CHECK(p.file_gamma == 0);  // no gAMA: sRGB
  for (const auto& f : {png, tga, jpg, hdr}) std::remove(f.c_str());
}

TEST_CASE("image files: PPM and PGM, binary and plain; OpenEXR") {
  std::string p6 = "P6\n# comment\n2 2\n255\n";
  p6.append(reinterpret_cast<const char*>(kQuad), sizeof kQuad);
  const std::string a = write_bytes("quad.ppm", p6);
  check_quad(read_image_file(a, ImageFormat::Ppm));
  const std::string b = write_bytes("quad3.ppm", "P3 2 2 255\n255 0 0  0 255 0\n0 0 255  255 255 255\n");
  check_quad(read_image_file(b, ImageFormat::Ppm));
  const std::string c = write_bytes("g.pgm", "P2\n2 1\n# max\n100\n0 50\n");
  const ImageFileData g = read_image_file(c, ImageFormat::Pgm);
  CHECK(g.gray);
  CHECK(g.rgba[4] == doctest::Approx(0.5));
  CHECK(g.rgba[6] == doctest::Approx(0.5));
  const std::string d = write_bytes("g5.pgm", std::string("P5 2 1 255\n\x00\x80", 13));
  CHECK(read_image_file(d, ImageFormat::Pgm).rgba[4] == doctest::Approx(128 / 255.0));

  Image img(2, 1);
  img.color[0] = RGB(0.25, 3.0, 0);
  img.color[1] = RGB(1, 1, 1);
  const std::string e = test::temp_path("two.exr");
  write_exr(e, img, false, false);
  const ImageFileData x = read_image_file(e, ImageFormat::Exr);
  CHECK(x.linear);
  CHECK(x.width == 2);
  CHECK(x.rgba[0] == doctest::Approx(0.25));
  CHECK(x.rgba[1] == doctest::Approx(3.0));
  for (const auto& f : {a, b, c, d, e}) std::remove(f.c_str());
}

TEST_CASE("image files: a palette PNG keeps its indices and tRNS alpha; gAMA is read") {
  const ImageFileData p = read_image_file(test::source_path("tests/reference/scenes/maps/palette4.png"), ImageFormat::Png);
  REQUIRE(p.palette_size == 4);
  REQUIRE(p.index.size() == 16);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) CHECK(p.index[size_t(4 * y + x)] == (x + y) % 4);
  CHECK(p.has_alpha);
  CHECK(p.rgba[4 * 3 + 3] == doctest::Approx(128 / 255.0));  // index 3: tRNS 128
}

TEST_CASE("image files: hostile files are refused with a reason") {
  const std::string empty = write_bytes("empty.png", "");
  CHECK(error_reading(empty) == "the file is empty");
  const std::string text = write_bytes("text.png", "this is not an image at all");
  CHECK(error_reading(text).rfind("not a readable image (", 0) == 0);
  // A PNG header claiming 100000 x 100000 pixels.
  std::ifstream in(test::source_path("tests/reference/scenes/maps/colors8.png"), std::ios::binary);
  std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string huge = png;
  huge.replace(16, 8, std::string("\x00\x01\x86\xa0\x00\x01\x86\xa0", 8));
  const std::string h = write_bytes("huge.png", huge);
  CHECK(error_reading(h).find("at most 32768 a side") != std::string::npos);
  const std::string t = write_bytes("cut.png", png.substr(0, png.size() / 2));
  CHECK(error_reading(t).rfind("the image data is damaged (", 0) == 0);
  const std::string pnm = write_bytes("cut.ppm", "P3 2 2 255\n1 2 3\n");
  CHECK(error_reading(pnm) == "the plain PNM data ends early or is not a number");
  const std::string big = write_bytes("big.ppm", "P3 99999999999 2 255\n");
  CHECK(error_reading(big) == "a number in the plain PNM file is too large");
  CHECK(error_reading(empty, ImageFormat::Tiff) ==
        "the 'tiff' image format is not supported (use png, jpeg, tga, gif, ppm, pgm, hdr or exr)");
  for (const auto& f : {empty, text, h, t, pnm, big}) std::remove(f.c_str());
}

TEST_CASE("image map: planar pixels, as POV-Ray picks them") {
  // A 2x2 image: POV-Ray's planar map puts pixel (col, row from the top) over
  // [col/2, (col+1)/2) x [1 - (row+1)/2, 1 - row/2), tiled; measured with pixel centres on
  // the boundaries (x = 0.5 picks the right column, y = 0.5 the top row).
  ImageFileData f;
  f.width = f.height = 2;
  for (int i = 0; i < 4; ++i) add_pixel(f, kQuad[3 * i] / 255.f, kQuad[3 * i + 1] / 255.f, kQuad[3 * i + 2] / 255.f);
  const ImageMap m(f, {});
  CHECK(m.lookup(Vec3(0.25, 0.75, 0)).rgb.isApprox(RGB(1, 0, 0)));
  CHECK(m.lookup(Vec3(0.75, 0.75, 5)).rgb.isApprox(RGB(0, 1, 0)));
  CHECK(m.lookup(Vec3(0.25, 0.25, 0)).rgb.isApprox(RGB(0, 0, 1)));
  CHECK(m.lookup(Vec3(0.5, 0.5, 0)).rgb.isApprox(RGB(0, 1, 0)));
  CHECK(m.lookup(Vec3(-0.75, 2.25, 0)).rgb.isApprox(RGB(0, 0, 1)));  // tiled
  ImageMapOptions once;
  once.once = true;
  const ImageMap o(f, once);
  const Color off = o.lookup(Vec3(1.5, 0.5, 0));
  CHECK(off.transmit == 1);
  CHECK(off.rgb.isApprox(RGB(1, 1, 1)));
  // Bilinear between pixel centres, wrapping; normalized distance weights 1/d^2 (measured:
  // 16 and 48 at distances 0.25 and 0.75 in x and y give 22.6).
  ImageMapOptions bi;
  bi.interpolate = 2;
  const ImageMap b(f, bi);
  CHECK(b.lookup(Vec3(0.5, 0.75, 0)).rgb.isApprox(RGB(0.5, 0.5, 0)));
  CHECK(b.lookup(Vec3(0.0, 0.75, 0)).rgb.isApprox(RGB(0.5, 0.5, 0)));  // wraps to the other side
  ImageFileData g;
  g.width = g.height = 2;
  for (float v : {16.f, 48.f, 16.f, 48.f}) add_pixel(g, v, v, v);
  ImageMapOptions nd;
  nd.interpolate = 4;
  const ImageMap n(g, nd);
  CHECK(n.lookup(Vec3(0.375, 0.625, 0)).rgb[0] == doctest::Approx(16 + 32 * (1.6 + 1 / 1.125) / (8 + 1.6 + 1.6 + 1 / 1.125)));
}

TEST_CASE("image map: spherical and cylindrical projections") {
  ImageFileData f;
  f.width = 4;
  f.height = 2;
  for (int i = 0; i < 8; ++i) add_pixel(f, float(i), 0, 0);
  ImageMapOptions sph;
  sph.map_type = 1;
  const ImageMap s(f, sph);
  double x, y;
  // +x on the equator: the image's left edge, halfway up; +z a quarter round; -z three.
  REQUIRE(s.image_coords(Vec3(2, 0, 0), x, y));
  CHECK(x == doctest::Approx(0));
  CHECK(y == doctest::Approx(1));
  REQUIRE(s.image_coords(Vec3(0, 0.0, 3), x, y));
  CHECK(x == doctest::Approx(1));
  REQUIRE(s.image_coords(Vec3(0, 0.0, -3), x, y));
  CHECK(x == doctest::Approx(3));
  REQUIRE(s.image_coords(Vec3(0, 1, 0), x, y));
  CHECK(y == doctest::Approx(0).epsilon(1e-12));  // the top edge at +y, wrapped
  CHECK_FALSE(s.image_coords(Vec3(0, 0, 0), x, y));
  ImageMapOptions cyl;
  cyl.map_type = 2;
  cyl.once = true;
  const ImageMap c(f, cyl);
  REQUIRE(c.image_coords(Vec3(-1, 0.25, 0), x, y));
  CHECK(x == doctest::Approx(2));
  CHECK(y == doctest::Approx(0.5));
  CHECK_FALSE(c.image_coords(Vec3(-1, 1.5, 0), x, y));  // once: one band only
}

TEST_CASE("image map: gamma, filter and transmit, use_index and use_alpha") {
  ImageFileData f;
  f.width = 2;
  f.height = 1;
  f.has_alpha = true;
  f.rgba = {0.5f, 0.5f, 0.5f, 1.f, 1.f, 1.f, 1.f, 0.25f};
  f.index = {0, 1};
  f.palette_size = 2;
  ImageMapOptions o;
  o.gamma.kind = ImageGamma::Kind::Srgb;
  const ImageMap srgb(f, o);
  CHECK(srgb.lookup(Vec3(0.25, 0.5, 0)).rgb[0] == doctest::Approx(0.2140).epsilon(1e-3));
  CHECK(srgb.lookup(Vec3(0.75, 0.5, 0)).transmit == doctest::Approx(0.75));  // alpha 0.25
  o.gamma.working_gamma = 2.2;
  CHECK(ImageMap(f, o).lookup(Vec3(0.25, 0.5, 0)).rgb[0] == doctest::Approx(std::pow(0.2140, 1 / 2.2)).epsilon(1e-3));
  ImageMapOptions t;
  t.filter_all = 0.3;
  t.transmit[0] = 0.6;
  const ImageMap ft(f, t);
  CHECK(ft.lookup(Vec3(0.25, 0.5, 0)).filter == doctest::Approx(0.3));
  CHECK(ft.lookup(Vec3(0.25, 0.5, 0)).transmit == doctest::Approx(0.6));
  // Values: a palette's alpha is not looked at; bump_map's use_index: the index itself.
  const ImageMap grey(f, {});
  CHECK(grey.value(Vec3(0.25, 0.5, 0)) == doctest::Approx(0.5));
  CHECK(grey.value(Vec3(0.75, 0.5, 0)) == doctest::Approx(1));
  ImageMapOptions idx;
  idx.use = ImageMapOptions::Use::Index;
  double x, y;
  const ImageMap indexed(f, idx);
  REQUIRE(indexed.image_coords(Vec3(0.75, 0.5, 0), x, y));
  CHECK(indexed.value_at(x, y) == doctest::Approx(1));
  // An alpha channel (no palette): grey over black; use_alpha: 1 - alpha.
  f.index.clear();
  f.palette_size = 0;
  CHECK(ImageMap(f, {}).value(Vec3(0.75, 0.5, 0)) == doctest::Approx(0.25));
  ImageMapOptions al;
  al.use = ImageMapOptions::Use::Alpha;  // (f has no palette now)
  CHECK(ImageMap(f, al).value(Vec3(0.75, 0.5, 0)) == doctest::Approx(0.75));
}

TEST_CASE("image files: a GIF's palette indices (POV-Ray renders quad.gif with transmit 2, 0.5 the same)") {
  const ImageFileData g = read_image_file(test::source_path("tests/reference/scenes/maps/quad.gif"), ImageFormat::Gif);
  REQUIRE(g.width == 2);
  REQUIRE(g.palette_size == 4);
  CHECK(g.index == std::vector<uint16_t>{3, 2, 1, 0});
  CHECK(g.rgba[0] == 1.f);  // index 3: white
  CHECK(g.rgba[4 * 1 + 2] == 1.f);  // index 2: blue
  ImageMapOptions o;
  o.transmit[2] = 0.5;
  CHECK(ImageMap(g, o).lookup(Vec3(0.75, 0.75, 0)).transmit == doctest::Approx(0.5));
}
