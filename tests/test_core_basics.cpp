// Core math, camera, transforms, output encoding and image writers.
#include <doctest/doctest.h>

#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <half.h>
#include <stb_image.h>

#include <cmath>
#include <filesystem>

#include "core/camera.h"
#include "core/image.h"
#include "core/scene.h"
#include "core/transform.h"
#include "tests/test_support.h"

using namespace pss;
using pss::test::temp_path;

TEST_CASE("POV-Ray rotations are left-handed: rotate y 90 maps +x to -z... and +z to +x") {
  const Transform r = Transform::rotate(Vec3(0, 90, 0));
  CHECK((r.point(Vec3(0, 0, 1)) - Vec3(1, 0, 0)).norm() < 1e-12);
  CHECK((r.point(Vec3(1, 0, 0)) - Vec3(0, 0, -1)).norm() < 1e-12);
  const Transform rx = Transform::rotate(Vec3(90, 0, 0));
  CHECK((rx.point(Vec3(0, 1, 0)) - Vec3(0, 0, 1)).norm() < 1e-12);
  const Transform rz = Transform::rotate(Vec3(0, 0, 90));
  CHECK((rz.point(Vec3(1, 0, 0)) - Vec3(0, 1, 0)).norm() < 1e-12);
}

namespace {

// POV-Ray's rotations as matrices on column vectors, written out (not built by Transform).
Mat4 rotation_x(double deg) {
  const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
  Mat4 m;
  m << 1, 0, 0, 0,  0, c, -s, 0,  0, s, c, 0,  0, 0, 0, 1;
  return m;
}
Mat4 rotation_y(double deg) {
  const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
  Mat4 m;
  m << c, 0, s, 0,  0, 1, 0, 0,  -s, 0, c, 0,  0, 0, 0, 1;
  return m;
}
Mat4 rotation_z(double deg) {
  const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
  Mat4 m;
  m << c, -s, 0, 0,  s, c, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1;
  return m;
}

}  // namespace

TEST_CASE("rotate <a,b,c> applies x, then y, then z: against hand-written matrices") {
  // rotate <90, 90, 0>: about x, (1, 2, 3) -> (1, -3, 2); then about y, -> (2, -3, -1).
  CHECK((Transform::rotate(Vec3(90, 90, 0)).point(Vec3(1, 2, 3)) - Vec3(2, -3, -1)).norm() < 1e-12);
  const Vec3 angles(30, -50, 70);
  const Mat4 expected = rotation_z(70) * rotation_y(-50) * rotation_x(30);
  const Transform r = Transform::rotate(angles);
  CHECK((r.matrix() - expected).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((r.inverse_matrix() - expected.inverse()).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("translate, scale and their composition against hand-written matrices") {
  Mat4 expected;  // scale <2, 3, 4>, then translate <1, -2, 5>
  expected << 2, 0, 0, 1,  0, 3, 0, -2,  0, 0, 4, 5,  0, 0, 0, 1;
  const Transform t = Transform::scale(Vec3(2, 3, 4)).then(Transform::translate(Vec3(1, -2, 5)));
  CHECK((t.matrix() - expected).cwiseAbs().maxCoeff() < 1e-12);
  Mat4 inverse;  // x = (x' - 1) / 2, ...
  inverse << 0.5, 0, 0, -0.5,  0, 1.0 / 3, 0, 2.0 / 3,  0, 0, 0.25, -1.25,  0, 0, 0, 1;
  CHECK((t.inverse_matrix() - inverse).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("transforms compose and invert; normals use the inverse transpose") {
  const Transform t = Transform::scale(Vec3(2, 1, 1)).then(Transform::translate(Vec3(1, 2, 3)));
  CHECK((t.point(Vec3(1, 1, 1)) - Vec3(3, 3, 4)).norm() < 1e-12);
  CHECK((t.inv_point(Vec3(3, 3, 4)) - Vec3(1, 1, 1)).norm() < 1e-12);
  // A plane x + y = const scaled by 2 in x: its normal (1,1,0) becomes (0.5,1,0).
  CHECK((t.normal(Vec3(1, 1, 0)) - Vec3(0.5, 1, 0)).norm() < 1e-12);
  CHECK_THROWS_AS(Transform::scale(Vec3(0, 1, 1)), std::invalid_argument);
}

TEST_CASE("POV-Ray matrix keyword: rows of a 4x3 matrix on row vectors") {
  const double v[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 5, 6, 7};
  CHECK((Transform::from_pov_matrix(v).point(Vec3(1, 1, 1)) - Vec3(6, 7, 8)).norm() < 1e-12);
  const double shear[12] = {1, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};  // x' = x, y' = x + y
  CHECK((Transform::from_pov_matrix(shear).point(Vec3(1, 0, 0)) - Vec3(1, 1, 0)).norm() < 1e-12);
  const double singular[12] = {0};
  CHECK_THROWS(Transform::from_pov_matrix(singular));
}

TEST_CASE("default camera rays: right 1.33, pixel centres") {
  Camera cam;
  const Ray c = cam.ray(0, 0);
  CHECK((c.dir - Vec3(0, 0, 1)).norm() < 1e-12);
  // Column 319 of 320: x0 = (319.5/320) - 0.5.
  const double x0 = 319.5 / 320 - 0.5;
  const Ray r = cam.ray(x0, 0);
  CHECK(r.dir.x() / r.dir.z() == doctest::Approx(x0 * 1.33));
  cam.type = Camera::Type::Orthographic;
  const Ray o = cam.ray(0.25, -0.5);
  CHECK((o.origin - Vec3(0.25 * 1.33, -0.5, 0)).norm() < 1e-12);
  CHECK((o.dir - Vec3(0, 0, 1)).norm() < 1e-12);
}

TEST_CASE("8-bit output encoding matches POV-Ray 3.7 measurements") {
  const OutputGamma srgb{};
  CHECK(int(encode_8bit(0.5, srgb)) == 188);
  CHECK(int(encode_8bit(0.7, srgb)) == 218);
  CHECK(int(encode_8bit(0.1, srgb)) == 89);
  CHECK(int(encode_8bit(1.7, srgb)) == 255);
  CHECK(int(encode_8bit(-1, srgb)) == 0);
  CHECK(int(encode_8bit(std::nan(""), srgb)) == 0);
  const OutputGamma legacy{true, 1.0};
  CHECK(int(encode_8bit(0.5, legacy)) == 128);
  const OutputGamma g22{false, 2.2};  // assumed_gamma 2.2 writes rgb 0.5 as 128
  CHECK(int(encode_8bit(0.5, g22)) == 128);
  GlobalSettings gs;
  gs.legacy_gamma = true;
  CHECK(output_gamma_for(gs).raw);
}

namespace {
Image gradient(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.color[img.index(x, y)] = RGB(double(x) / (w - 1), double(y) / (h - 1), 0.25);
  return img;
}
}  // namespace

TEST_CASE("PNG round trip, written whole through a temporary name") {
  const std::string path = temp_path("roundtrip.png");
  const Image img = gradient(17, 9);
  write_png(path, img, OutputGamma{});
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 3);
  REQUIRE(data != nullptr);
  CHECK(w == 17);
  CHECK(h == 9);
  CHECK(int(data[(4 * 17 + 16) * 3 + 0]) == 255);
  CHECK(int(data[2]) == int(encode_8bit(0.25, OutputGamma{})));
  stbi_image_free(data);
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
    CHECK(e.path().string().find(std::filesystem::path(path).filename().string() + ".tmp") == std::string::npos);
  std::filesystem::remove(path);
  CHECK_THROWS_AS(write_png("/nonexistent-dir/x.png", img, OutputGamma{}), std::runtime_error);
  CHECK_FALSE(std::filesystem::exists("/nonexistent-dir/x.png"));
}

TEST_CASE("EXR holds linear half RGBA plus depth and normal layers") {
  const std::string path = temp_path("layers.exr");
  Image img = gradient(8, 4);
  img.depth.assign(32, 2.5f);
  img.normal.assign(32, Vec3(0, 0, -1));
  write_exr(path, img, true, true);
  Imf::InputFile in(path.c_str());
  const auto& ch = in.header().channels();
  CHECK(ch.findChannel("R") != nullptr);
  CHECK(ch.findChannel("A") != nullptr);
  CHECK(ch.findChannel("Z") != nullptr);
  CHECK(ch.findChannel("N.Z") != nullptr);
  std::vector<half> r(32);
  std::vector<float> z(32);
  std::vector<half> nz(32);
  Imf::FrameBuffer fb;
  fb.insert("R", Imf::Slice(Imf::HALF, reinterpret_cast<char*>(r.data()), sizeof(half), sizeof(half) * 8));
  fb.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(z.data()), sizeof(float), sizeof(float) * 8));
  fb.insert("N.Z", Imf::Slice(Imf::HALF, reinterpret_cast<char*>(nz.data()), sizeof(half), sizeof(half) * 8));
  in.setFrameBuffer(fb);
  in.readPixels(0, 3);
  CHECK(float(r[7]) == doctest::Approx(1.0));
  CHECK(float(r[3]) == doctest::Approx(3.0 / 7.0).epsilon(1e-3));
  CHECK(z[5] == doctest::Approx(2.5));
  CHECK(float(nz[0]) == doctest::Approx(-1.0));
  std::filesystem::remove(path);
}
