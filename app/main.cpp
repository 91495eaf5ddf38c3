// pssray: render a POV-Ray style scene (.pss / .pov) to PNG or OpenEXR.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/cli.h"
#include "app/stats_report.h"
#include "core/image.h"
#include "core/render.h"
#include "parser/load_scene.h"

namespace {

constexpr int kExitSceneError = 1;
constexpr int kExitUsage = 2;

const char* kFooter = R"(POV-Ray style options are accepted too (case-insensitive, one per argument):
  +I<scene> +O<out> +W<n> +H<n> +A[threshold] -A +FN (PNG) +FE (OpenEXR) +WT<n>
  +L<include dir> -D (no display: ignored) -V (ignored)

Output format follows the extension of -o (.png or .exr); the default output is the scene
name with .png. EXR files are half-float linear RGBA; --aov depth,normal adds Z (float)
and N.X/N.Y/N.Z layers. Files are written under a temporary name and renamed when complete.

Anti-aliasing (--aa T): one ray per pixel, then every pixel whose colour differs from its
left or top neighbour by at least T (POV-Ray's measure) is supersampled on a jittered 3x3
grid, as POV-Ray's method 1 does; the jitter is a hash of the position, so images are
identical whatever the thread count.

Exit codes: 0 success, 1 scene or data error, 2 usage error.)";

std::string default_output(const std::string& scene, char format) {
  std::filesystem::path p(scene);
  p.replace_extension(format == 'E' ? ".exr" : ".png");
  return p.filename().string();
}

bool ends_with_ci(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i]) return false;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using Clock = std::chrono::steady_clock;
  pss::CliOptions opt;
  std::string format;
  CLI::App app{"pssray - ray tracer for POV-Ray scenes with point set surfaces", "pssray"};
  app.add_option("scene", opt.scene, "scene file (.pss or .pov)")->required();
  app.add_option("-o,--output", opt.output, "output image (.png or .exr)");
  app.add_option("-W,--width", opt.width, "image width in pixels (default 320)")->check(CLI::Range(1, 65536));
  app.add_option("-H,--height", opt.height, "image height in pixels (default 240)")->check(CLI::Range(1, 65536));
  app.add_option("--aa", opt.aa_threshold, "anti-aliasing threshold, e.g. 0.3 (default off)");
  app.add_option("-j,--threads", opt.threads, "render threads (default: all cores)")->check(CLI::Range(0, 1024));
  app.add_flag("-q,--quiet", opt.quiet, "no progress line and no summary");
  app.add_option("--stats", opt.stats_file, "write render statistics as JSON to this file");
  app.add_option("--aov", opt.aovs, "extra EXR layers: depth, normal")->delimiter(',')->check(CLI::IsMember({"depth", "normal"}));
  app.add_option("-L,--include", opt.include_paths, "include / data search directory (repeatable)");
  app.add_option("--format", format, "output format when -o has no known extension: png or exr")
      ->check(CLI::IsMember({"png", "exr"}));
  app.footer(kFooter);

  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  try {
    args = pss::translate_povray_args(args);
    std::reverse(args.begin(), args.end());  // CLI11 takes them in reverse order
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << "pssray: " << e.what() << "\n";
    return kExitUsage;
  }
  constexpr long kMaxPixels = 1L << 28;  // 16384 x 16384: beyond that the image buffers alone exceed 8 GiB
  if (long(opt.width) * long(opt.height) > kMaxPixels) {
    std::cerr << "pssray: " << opt.width << " x " << opt.height << " pixels is more than the limit of " << kMaxPixels << "\n";
    return kExitUsage;
  }
  if (std::isnan(opt.aa_threshold)) {
    std::cerr << "pssray: --aa needs a number\n";
    return kExitUsage;
  }
  char fmt = format == "exr" ? 'E' : format == "png" ? 'N' : 0;
  if (opt.output.empty()) opt.output = default_output(opt.scene, fmt);
  if (ends_with_ci(opt.output, ".exr")) fmt = 'E';
  else if (ends_with_ci(opt.output, ".png")) fmt = 'N';
  else if (!fmt) {
    std::cerr << "pssray: cannot tell the output format of '" << opt.output << "' (use .png or .exr)\n";
    return kExitUsage;
  }
  const bool want_depth = std::find(opt.aovs.begin(), opt.aovs.end(), "depth") != opt.aovs.end();
  const bool want_normal = std::find(opt.aovs.begin(), opt.aovs.end(), "normal") != opt.aovs.end();
  if ((want_depth || want_normal) && fmt != 'E') {
    std::cerr << "pssray: --aov needs OpenEXR output (-o name.exr)\n";
    return kExitUsage;
  }

  pss::RunTimes times;
  try {
    const auto t0 = Clock::now();
    pss::ParseOptions popt;
    popt.include_paths = opt.include_paths;
    popt.image_width = opt.width;
    popt.image_height = opt.height;
    const pss::Scene scene = pss::load_scene_file(opt.scene, popt);
    times.parse_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    times.shape_setup_seconds = scene.seconds_shape_setup;
    for (const std::string& w : scene.warnings) std::cerr << w << "\n";

    pss::RenderOptions ropt;
    ropt.width = opt.width;
    ropt.height = opt.height;
    ropt.aa_threshold = opt.aa_threshold;
    ropt.threads = opt.threads;
    ropt.progress = !opt.quiet && isatty(STDERR_FILENO);
    ropt.want_depth = want_depth;
    ropt.want_normal = want_normal;
    pss::RenderStats stats;
    const pss::Image img = pss::render(scene, ropt, stats);

    const auto t1 = Clock::now();
    if (fmt == 'E') pss::write_exr(opt.output, img, want_depth, want_normal);
    else pss::write_png(opt.output, img, pss::output_gamma_for(scene.globals));
    times.write_seconds = std::chrono::duration<double>(Clock::now() - t1).count();

    if (!opt.quiet) std::cerr << pss::stats_summary(stats, times);
    if (!opt.stats_file.empty()) pss::write_stats_json(opt.stats_file, stats, times);
  } catch (const pss::SceneError& e) {
    std::cerr << e.what() << "\n";
    return kExitSceneError;
  } catch (const std::exception& e) {
    std::cerr << "pssray: error: " << e.what() << "\n";
    return kExitSceneError;
  }
  return 0;
}
