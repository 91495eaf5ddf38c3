// Image tests against POV-Ray itself: each scene in tests/reference/scenes was rendered by
// Debian's POV-Ray 3.7 without anti-aliasing (tests/reference/make_references.sh). pssray's
// render of the same file, encoded to 8-bit RGB, is compared pixel by pixel and gated on what
// it achieved when the gate was set: the largest difference in levels of any channel, and the
// number of pixels where some channel differs at all (kGates below; the rule is in
// tests/reference/README.md). A PSNR threshold cannot tell a lost highlight from noise: with
// metallic highlights removed 06_finish still scores 40 dB.
// The render size is the reference's size, so a scene can be re-rendered larger without
// touching the comparison (but its figures in kGates must be measured again). On failure the
// pssray render and an amplified difference image are written next to the test binary
// (reference_out/) for inspection.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/render.h"
#include "core/scene.h"
#include "core/shapes/mesh/mesh_file.h"
#include "parser/load_scene.h"
#include "tests/test_support.h"

// stb_image comes from Debian's libstb, which the tests link (CMakeLists.txt). No copy of its
// implementation here: in a unity build a copy compiled after another file's plain
// #include <stb_image.h> is not static, and its PNG-only decoder then replaces libstb's.
#if __has_include(<stb_image.h>)
#include <stb_image.h>
#else
#include <stb/stb_image.h>
#endif

namespace {

struct Rgb8Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // row-major from the top-left, 3 bytes a pixel
};

Rgb8Image read_png_rgb8(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 3);
  if (!data) throw std::runtime_error("cannot read reference image " + path);
  Rgb8Image img;
  img.width = w;
  img.height = h;
  img.rgb.assign(data, data + size_t(w) * size_t(h) * 3);
  stbi_image_free(data);
  return img;
}

Rgb8Image to_rgb8(const pss::Image& img, const pss::OutputGamma& g) {
  Rgb8Image out;
  out.width = img.width;
  out.height = img.height;
  out.rgb.reserve(img.color.size() * 3);
  for (const pss::RGB& c : img.color)
    for (int k = 0; k < 3; ++k) out.rgb.push_back(pss::encode_8bit(double(c[k]), g));
  return out;
}

struct Comparison {
  int max_diff = 0;           // levels, the largest over all pixels and channels
  size_t pixels_differ = 0;   // pixels where some channel differs by at least one level
  double psnr = 0;            // dB, infinity when identical; reported, not gated
};

Comparison compare(const Rgb8Image& a, const Rgb8Image& b) {
  Comparison c;
  double sum_sq = 0;
  const size_t n = a.rgb.size() / 3;
  for (size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int k = 0; k < 3; ++k) {
      const int d = std::abs(int(a.rgb[3 * i + k]) - int(b.rgb[3 * i + k]));
      sum_sq += double(d) * double(d);
      worst = std::max(worst, d);
    }
    if (worst > 0) ++c.pixels_differ;
    c.max_diff = std::max(c.max_diff, worst);
  }
  const double mse = sum_sq / double(a.rgb.size());
  c.psnr = mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
  return c;
}

// What each scene achieved against POV-Ray when its gate was set: the largest difference in
// levels and the number of differing pixels. A change that makes a scene worse than its
// figures plus the margin of limit_of() fails; one that makes it better lowers its row. A new
// scene gets a row the same way (tests/reference/README.md).
struct Gate {
  const char* scene;
  int max_diff;          // levels
  size_t pixels_differ;  // of the reference's width x height
};
constexpr Gate kGates[] = {
    {"01_basics", 0, 0},       {"02_primitives", 1, 1},        {"03_transforms", 0, 0},
    {"04_csg", 0, 0},          {"05_merge_transparent", 5, 1}, {"06_finish", 1, 2},
    {"07_reflection", 0, 0},   {"08_refraction", 0, 0},        {"09_shadows", 0, 0},
    {"10_area_light", 1, 8},   {"11_orthographic", 0, 0},      {"12_camera_sky_angle", 0, 0},
    {"13_language", 0, 0},     {"14_legacy_gamma", 0, 0},      {"15_negative_light", 0, 0},
    {"16_splines", 0, 0},
    {"17_light_group", 1, 1}, {"18_tiles", 106, 134}, {"19_uv_mapping_object", 0, 0},  // 18: README
    // noise_generator 3, wood's turbulence, woods.inc (20-24)
    {"20_noise_gen3", 1, 2},
    {"21_noise_gen3_turbulence", 1, 11}, {"22_wood_turbulence", 0, 0}, {"23_woods_inc", 0, 0},
    {"24_noise_gen3_normals", 103, 1388},  // open: the wrinkles normal (README); the rest identical
    // patterns: spiral2, the object pattern, tiling (25-29)
    {"25_spiral2", 1, 74}, {"26_object_pattern", 0, 0}, {"27_tiling", 0, 0},
    {"28_tiling_polygons", 0, 0}, {"29_tiling_lit", 0, 0},  // tilings 7-24
    {"30_pavement", 0, 0},
    {"32_crackle", 0, 0},  // crackle metrics, form, offset, solid, cells, a crackle normal
    {"34_area_light_jitter", 10, 1124},  // jitter's random samples: 53.5 dB, as POV-Ray vs POV-Ray
    {"37_interior_texture", 0, 0},
    // average of textures, material_map, function images (38); irid (39)
    {"38_average_material", 124, 43}, {"39_irid", 1, 1},  // 38: README
    // finishes and interiors (40-49)
    {"40_variable_reflection", 0, 0}, {"41_interior_fade", 49, 2}, {"42_finish_albedo_back", 0, 0},
    {"43_normals", 98, 11}, {"44_layered", 0, 0}, {"45_texture_map", 87, 791},  // open: README
    // shapes (46-)
    {"46_quadric", 0, 0},
    {"47_poly", 0, 0},
    {"48_functions", 0, 0},
    {"49_clipped", 0, 0},
    // image maps, bump maps, image patterns, uv mapping (50-53)
    {"50_image_map", 0, 0}, {"51_bump_map", 3, 1398}, {"52_image_pattern", 5, 2426}, {"53_uv_mapping", 87, 8},
    // meshes (54-57)
    {"54_mesh_bunny", 110, 24}, {"55_mesh_shapes", 0, 0},  // 54: README
    {"56_bicubic_patch", 0, 0},
    {"57_hf_macros", 1, 1},  // shapes.inc's HF_Square and HF_Sphere (inline mesh2 through HFCreate_)
    // object modifiers: no_image, no_reflection, double_illuminate (59)
    {"59_visibility", 0, 0},
    // atmosphere, lights, cameras (60-79)
    {"60_sky_sphere", 0, 0}, {"61_fog", 5, 531}, {"62_ground_fog", 2, 3220},  // 62: fog turbulence formula
    {"63_spot_cylinder_parallel", 1, 44}, {"64_camera_fisheye", 0, 0}, {"65_camera_ultra_wide_angle", 0, 0},
    {"66_camera_omnimax", 48, 20},  // checker edges at the horizon (README)
    {"67_camera_panoramic", 0, 0}, {"68_camera_spherical", 0, 0}, {"69_camera_cylinder1", 0, 0},
    {"70_camera_cylinder2", 0, 0}, {"71_camera_cylinder3", 0, 0}, {"72_camera_cylinder4", 0, 0},
    {"73_camera_focal_blur", 74, 7324},  // our own lens samples: 32.5 dB
    {"74_camera_normal", 0, 0}, {"75_rainbow", 0, 0},
    // animation frames (76: +KFI1 +KFF3)
    {"76_animation1", 0, 0}, {"76_animation2", 0, 0}, {"76_animation3", 0, 0},
    {"77_mesh_camera", 0, 0}, {"78_projected_through", 0, 0},
    {"79_area_light_even", 1, 3},
    // sweeps, revolutions, text (80-89)
    {"80_sweeps", 1, 3},
    {"81_ovus", 0, 0},
    // area lights (82-83; 79 above)
    {"82_area_light_adaptive", 1, 7},
    {"83_area_light_circular_orient", 4, 105},  // circular/orient sample positions: README
    // implicit shapes (90-99)
    {"90_isosurface", 70, 19},    // the root at the far end of POV-Ray's last interval: rims
    {"91_blob", 45, 211},         // per-component textures: the strongest, not POV-Ray's blend
    {"92_height_field", 134, 1218},  // smooth: POV-Ray interpolates 16-bit normals after the whole transform
    {"93_julia_fractal", 162, 2045},  // thin slabs met between samples; POV-Ray misses more of the hypercomplex one's
    {"94_parametric", 153, 2616},     // hits at the entry of boxes within the accuracy: edges and the ribbon's rims
};

// The margin over a scene's figures: one level more, and 10% more differing pixels (at least
// 4), so that rounding on another libm or compiler does not fail the gate while a lost
// feature (a highlight, merge's hidden internal surfaces) still does.
struct Limit {
  int max_diff;
  size_t pixels_differ;
};
Limit limit_of(const Gate& g) { return {g.max_diff + 1, g.pixels_differ + std::max<size_t>(4, g.pixels_differ / 10)}; }

const Gate* gate_for(const std::string& name) {
  for (const Gate& g : kGates)
    if (name == g.scene) return &g;
  return nullptr;
}

std::filesystem::path output_dir() {
#ifdef PSSRAY_BINARY
  return std::filesystem::path(PSSRAY_BINARY).parent_path() / "reference_out";
#else
  return std::filesystem::temp_directory_path() / "pssray_reference_out";
#endif
}

// The difference image is written as plain values, no gamma.
pss::OutputGamma raw_output() {
  pss::OutputGamma g;
  g.raw = true;
  return g;
}

// Writes the pssray render and |render - reference| x 8 (linear PNG) for a failed scene.
void write_failure_images(const std::string& name, const pss::Image& render, const pss::OutputGamma& g,
                          const Rgb8Image& ours, const Rgb8Image& ref) {
  const auto dir = output_dir();
  std::filesystem::create_directories(dir);
  pss::write_png((dir / (name + ".png")).string(), render, g);
  pss::Image diff(ours.width, ours.height);
  for (size_t i = 0; i < diff.color.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const int d = std::abs(int(ours.rgb[3 * i + k]) - int(ref.rgb[3 * i + k]));
      diff.color[i][k] = std::min(1.0, 8.0 * d / 255.0);
    }
  pss::write_png((dir / (name + "_diff.png")).string(), diff, raw_output());
  MESSAGE("render written to " << (dir / (name + ".png")).string());
}

// frame > 0: frame `frame` of an animation of frames 1 to 3 over clock 0 to 1 (POV-Ray's
// +KFI1 +KFF3, make_references.sh), whose reference is NAME<frame>.png.
void check_scene(const std::string& scene_name, int frame = 0, pss::ParseOptions popt = {}) {
  const std::string name = frame > 0 ? scene_name + std::to_string(frame) : scene_name;
  const std::string scene_path = pss::test::source_path("tests/reference/scenes/" + scene_name + ".pov");
  const std::string ref_path = pss::test::source_path("tests/reference/images/" + name + ".png");
  const Rgb8Image ref = read_png_rgb8(ref_path);

  if (frame > 0) {
    popt.animation.clock_on = true;
    popt.animation.frame_number = frame;
    popt.animation.initial_frame = 1;
    popt.animation.final_frame = 3;
    popt.animation.initial_clock = 0;
    popt.animation.final_clock = 1;
    popt.animation.clock_delta = 0.5;
    popt.animation.clock = 0.5 * (frame - 1);
  }
  const pss::Scene scene = pss::load_scene_file(scene_path, popt);
  pss::RenderOptions opt;
  opt.width = ref.width;
  opt.height = ref.height;
  opt.aa_threshold = -1;  // the references are rendered with -A
  opt.threads = 0;
  pss::RenderStats stats;
  const pss::Image img = pss::render(scene, opt, stats);
  REQUIRE(img.width == ref.width);
  REQUIRE(img.height == ref.height);

  const pss::OutputGamma gamma = pss::output_gamma_for(scene.globals);
  const Rgb8Image ours = to_rgb8(img, gamma);
  const Comparison c = compare(ours, ref);
  MESSAGE(name << ": max diff " << c.max_diff << " levels, " << c.pixels_differ << " of " << ref.width * ref.height
               << " pixels differ, PSNR " << (std::isinf(c.psnr) ? 999.0 : c.psnr) << " dB");
  const Gate* gate = gate_for(name);
  bool ok = gate != nullptr;
  CHECK_MESSAGE(ok, name << " has no row in kGates (see tests/reference/README.md)");
  if (gate) {
    const Limit lim = limit_of(*gate);
    CAPTURE(lim.max_diff);
    CAPTURE(lim.pixels_differ);
    CHECK(c.max_diff <= lim.max_diff);
    CHECK(c.pixels_differ <= lim.pixels_differ);
    ok = c.max_diff <= lim.max_diff && c.pixels_differ <= lim.pixels_differ;
  }
  if (!ok) write_failure_images(name, img, gamma, ours, ref);
}

}  // namespace

TEST_CASE("render reference: 76_animation frames 1 to 3") {
  for (int frame = 1; frame <= 3; ++frame) check_scene("76_animation", frame);
}
TEST_CASE("render reference: 01_basics") { check_scene("01_basics"); }
TEST_CASE("render reference: 02_primitives") { check_scene("02_primitives"); }
TEST_CASE("render reference: 03_transforms") { check_scene("03_transforms"); }
TEST_CASE("render reference: 04_csg") { check_scene("04_csg"); }
TEST_CASE("render reference: 05_merge_transparent") { check_scene("05_merge_transparent"); }
TEST_CASE("render reference: 06_finish") { check_scene("06_finish"); }
TEST_CASE("render reference: 07_reflection") { check_scene("07_reflection"); }
TEST_CASE("render reference: 08_refraction") { check_scene("08_refraction"); }
TEST_CASE("render reference: 09_shadows") { check_scene("09_shadows"); }
TEST_CASE("render reference: 10_area_light") { check_scene("10_area_light"); }
TEST_CASE("render reference: 11_orthographic") { check_scene("11_orthographic"); }
TEST_CASE("render reference: 12_camera_sky_angle") { check_scene("12_camera_sky_angle"); }
TEST_CASE("render reference: 13_language") { check_scene("13_language"); }
TEST_CASE("render reference: 14_legacy_gamma") { check_scene("14_legacy_gamma"); }
TEST_CASE("render reference: 15_negative_light") { check_scene("15_negative_light"); }
TEST_CASE("render reference: 16_splines") { check_scene("16_splines"); }
TEST_CASE("render reference: 17_light_group") { check_scene("17_light_group"); }
TEST_CASE("render reference: 18_tiles") { check_scene("18_tiles"); }
TEST_CASE("render reference: 19_uv_mapping_object") { check_scene("19_uv_mapping_object"); }
TEST_CASE("render reference: 40_variable_reflection") { check_scene("40_variable_reflection"); }
TEST_CASE("render reference: 41_interior_fade") { check_scene("41_interior_fade"); }
TEST_CASE("render reference: 42_finish_albedo_back") { check_scene("42_finish_albedo_back"); }
TEST_CASE("render reference: 43_normals") { check_scene("43_normals"); }
TEST_CASE("render reference: 44_layered") { check_scene("44_layered"); }
TEST_CASE("render reference: 45_texture_map") { check_scene("45_texture_map"); }
TEST_CASE("render reference: 46_quadric") { check_scene("46_quadric"); }
TEST_CASE("render reference: 47_poly") { check_scene("47_poly"); }
TEST_CASE("render reference: 48_functions") { check_scene("48_functions"); }
TEST_CASE("render reference: 49_clipped") { check_scene("49_clipped"); }
TEST_CASE("render reference: 38_average_material") { check_scene("38_average_material"); }
TEST_CASE("render reference: 39_irid") { check_scene("39_irid"); }
TEST_CASE("render reference: 50_image_map") { check_scene("50_image_map"); }
TEST_CASE("render reference: 51_bump_map") { check_scene("51_bump_map"); }
TEST_CASE("render reference: 52_image_pattern") { check_scene("52_image_pattern"); }
TEST_CASE("render reference: 53_uv_mapping") { check_scene("53_uv_mapping"); }
// 54 as it stands reads the bunny as a file mesh; given bunny_mesh2_flat.inc (the mesh2 that
// make_references.sh has POV-Ray read, written here the same way as bench/make_bunny_mesh2.py
// --flat writes it) it reads that mesh2: both must match POV-Ray's image.
TEST_CASE("render reference: 54_mesh_bunny") { check_scene("54_mesh_bunny"); }
TEST_CASE("render reference: 54_mesh_bunny as mesh2") {
  const auto mesh = pss::read_mesh_file(pss::test::source_path("bench/data/bunny_mesh.ply"));
  const auto dir = std::filesystem::temp_directory_path() / "pssray_test_54_mesh2";
  std::filesystem::create_directories(dir);
  {
    std::FILE* f = std::fopen((dir / "bunny_mesh2_flat.inc").string().c_str(), "w");
    REQUIRE(f);
    std::fprintf(f, "#declare Bunny = mesh2 {\n  vertex_vectors { %zu,\n", mesh->vertices.size());
    for (size_t i = 0; i < mesh->vertices.size(); ++i) {
      const pss::Vec3& p = mesh->vertices[i];
      std::fprintf(f, "%s<%.7g,%.7g,%.7g>", i ? ",\n" : "", p.x(), p.y(), p.z());
    }
    std::fprintf(f, "\n  }\n  face_indices { %zu,\n", mesh->triangles.size());
    for (size_t i = 0; i < mesh->triangles.size(); ++i) {
      const auto& v = mesh->triangles[i].v;
      std::fprintf(f, "%s<%d,%d,%d>", i ? ",\n" : "", v[0], v[1], v[2]);
    }
    std::fprintf(f, "\n  }\n  inside_vector <0, 0, 1>\n}\n");
    std::fclose(f);
  }
  pss::ParseOptions parse;
  parse.include_paths = {dir.string()};
  check_scene("54_mesh_bunny", 0, parse);
  std::filesystem::remove_all(dir);
}
TEST_CASE("render reference: 55_mesh_shapes") { check_scene("55_mesh_shapes"); }
TEST_CASE("render reference: 56_bicubic_patch") { check_scene("56_bicubic_patch"); }
TEST_CASE("render reference: 57_hf_macros") { check_scene("57_hf_macros"); }
TEST_CASE("render reference: 59_visibility") { check_scene("59_visibility"); }

// Every scene in the folder has figures in kGates (and a test case above) and a committed
// reference image.
TEST_CASE("render reference: every scene is gated and has a reference") {
  std::vector<std::string> gated;
  for (const Gate& g : kGates) gated.push_back(g.scene);
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::directory_iterator(pss::test::source_path("tests/reference/scenes")))
    if (e.path().extension() == ".pov") {
      const std::string stem = e.path().stem().string();
      if (stem != "76_animation") found.push_back(stem);
      else  // an animation: its frames 1 to 3 (make_references.sh's ANIMATIONS)
        for (const char* frame : {"1", "2", "3"}) found.push_back(stem + frame);
    }
  std::sort(found.begin(), found.end());
  CHECK(found == gated);
  for (const auto& name : gated)
    CHECK_MESSAGE(std::filesystem::exists(pss::test::source_path("tests/reference/images/" + name + ".png")),
                  name << " has no reference image");
}
TEST_CASE("render reference: 60_sky_sphere") { check_scene("60_sky_sphere"); }
TEST_CASE("render reference: 61_fog") { check_scene("61_fog"); }
TEST_CASE("render reference: 62_ground_fog") { check_scene("62_ground_fog"); }
TEST_CASE("render reference: 63_spot_cylinder_parallel") { check_scene("63_spot_cylinder_parallel"); }
TEST_CASE("render reference: 64_camera_fisheye") { check_scene("64_camera_fisheye"); }
TEST_CASE("render reference: 65_camera_ultra_wide_angle") { check_scene("65_camera_ultra_wide_angle"); }
TEST_CASE("render reference: 66_camera_omnimax") { check_scene("66_camera_omnimax"); }
TEST_CASE("render reference: 67_camera_panoramic") { check_scene("67_camera_panoramic"); }
TEST_CASE("render reference: 68_camera_spherical") { check_scene("68_camera_spherical"); }
TEST_CASE("render reference: 69_camera_cylinder1") { check_scene("69_camera_cylinder1"); }
TEST_CASE("render reference: 70_camera_cylinder2") { check_scene("70_camera_cylinder2"); }
TEST_CASE("render reference: 71_camera_cylinder3") { check_scene("71_camera_cylinder3"); }
TEST_CASE("render reference: 72_camera_cylinder4") { check_scene("72_camera_cylinder4"); }
TEST_CASE("render reference: 73_camera_focal_blur") { check_scene("73_camera_focal_blur"); }
TEST_CASE("render reference: 74_camera_normal") { check_scene("74_camera_normal"); }
TEST_CASE("render reference: 77_mesh_camera") { check_scene("77_mesh_camera"); }
TEST_CASE("render reference: 78_projected_through") { check_scene("78_projected_through"); }
TEST_CASE("render reference: 79_area_light_even") { check_scene("79_area_light_even"); }
TEST_CASE("render reference: 82_area_light_adaptive") { check_scene("82_area_light_adaptive"); }
TEST_CASE("render reference: 34_area_light_jitter") { check_scene("34_area_light_jitter"); }
TEST_CASE("render reference: 83_area_light_circular_orient") { check_scene("83_area_light_circular_orient"); }
TEST_CASE("render reference: 75_rainbow") { check_scene("75_rainbow"); }
TEST_CASE("render reference: 20_noise_gen3") { check_scene("20_noise_gen3"); }
TEST_CASE("render reference: 21_noise_gen3_turbulence") { check_scene("21_noise_gen3_turbulence"); }
TEST_CASE("render reference: 22_wood_turbulence") { check_scene("22_wood_turbulence"); }
TEST_CASE("render reference: 23_woods_inc") { check_scene("23_woods_inc"); }
TEST_CASE("render reference: 24_noise_gen3_normals") { check_scene("24_noise_gen3_normals"); }
TEST_CASE("render reference: 25_spiral2") { check_scene("25_spiral2"); }
TEST_CASE("render reference: 26_object_pattern") { check_scene("26_object_pattern"); }
TEST_CASE("render reference: 27_tiling") { check_scene("27_tiling"); }
TEST_CASE("render reference: 28_tiling_polygons") { check_scene("28_tiling_polygons"); }
TEST_CASE("render reference: 29_tiling_lit") { check_scene("29_tiling_lit"); }
TEST_CASE("render reference: 30_pavement") { check_scene("30_pavement"); }
TEST_CASE("render reference: 32_crackle") { check_scene("32_crackle"); }
TEST_CASE("render reference: 37_interior_texture") { check_scene("37_interior_texture"); }
TEST_CASE("render reference: 80_sweeps") { check_scene("80_sweeps"); }
TEST_CASE("render reference: 81_ovus") { check_scene("81_ovus"); }
TEST_CASE("render reference: 90_isosurface") { check_scene("90_isosurface"); }
TEST_CASE("render reference: 91_blob") { check_scene("91_blob"); }
TEST_CASE("render reference: 92_height_field") { check_scene("92_height_field"); }
TEST_CASE("render reference: 93_julia_fractal") { check_scene("93_julia_fractal"); }
TEST_CASE("render reference: 94_parametric") { check_scene("94_parametric"); }
