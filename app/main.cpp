// pssray: render a POV-Ray style scene (.pss / .pov) to PNG or OpenEXR.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/animation.h"
#include "app/cli.h"
#include "app/interrupt.h"
#include "app/stats_report.h"
#include "core/file_output.h"
#include "core/image.h"
#include "core/render.h"
#include "parser/load_scene.h"

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kExitSceneError = 1;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// #debug text as the scene gives it; an error printed after text without its newline starts
// on a line of its own.
bool g_debug_line_open = false;
void print_debug_text(const std::string& text) {
  std::cerr << text << std::flush;
  if (!text.empty()) g_debug_line_open = text.back() != '\n';
}
void end_debug_line() {
  if (g_debug_line_open) std::cerr << "\n";
  g_debug_line_open = false;
}

pss::ParseOptions parse_options_for(const pss::CliOptions& opt) {
  pss::ParseOptions popt;
  popt.debug_output = print_debug_text;
  popt.include_paths = opt.include_paths;
  if (opt.no_default_include) popt.default_include_path.clear();
  popt.allow_read = opt.allow_read;
  popt.allow_write = opt.allow_write;
  popt.image_width = opt.width;
  popt.image_height = opt.height;
  popt.declares = opt.declares;
  return popt;
}

pss::RenderOptions render_options_for(const pss::CliOptions& opt) {
  pss::RenderOptions ropt;
  ropt.width = opt.width;
  ropt.height = opt.height;
  ropt.aa_threshold = opt.aa_threshold;
  ropt.threads = opt.threads;
  ropt.progress = !opt.quiet && isatty(STDERR_FILENO);
  ropt.want_depth = opt.want_depth();
  ropt.want_normal = opt.want_normal();
  ropt.cancel = &pss::interrupt_flag();
  return ropt;
}

void write_image(const pss::CliOptions& opt, const pss::Image& img, const pss::Scene& scene) {
  if (opt.exr) pss::write_exr(opt.output, img, opt.want_depth(), opt.want_normal());
  else pss::write_png(opt.output, img, pss::output_gamma_for(scene.globals));
}

// After a signal stopped the render: the finished part, or nothing with --no-partial or when
// no pixel was finished.
int finish_interrupted(const pss::CliOptions& opt, const pss::Image& img, const pss::Scene& scene,
                       const pss::RenderStats& stats, int sig) {
  char done[160];
  if (stats.pixels_done == stats.pixels)
    std::snprintf(done, sizeof done, "all %llu pixels rendered, anti-aliasing unfinished", (unsigned long long)stats.pixels);
  else
    std::snprintf(done, sizeof done, "%llu of %llu pixels rendered (%.1f%%), the rest black",
                  (unsigned long long)stats.pixels_done, (unsigned long long)stats.pixels,
                  100.0 * double(stats.pixels_done) / double(stats.pixels));
  // An image with no pixel rendered would replace the old file with nothing of value.
  if (opt.no_partial || stats.pixels_done == 0) {
    std::cerr << "pssray: interrupted by " << pss::signal_name(sig) << " with " << done << "; nothing written"
              << (opt.no_partial ? " (--no-partial)\n" : "\n");
  } else {
    write_image(opt, img, scene);
    std::cerr << "pssray: interrupted by " << pss::signal_name(sig) << ": wrote partial image " << opt.output << " with "
              << done << "\n";
  }
  return 128 + sig;
}

// One frame (a still is one too): the scene parsed afresh with the frame's clock values.
int run_frame(const pss::CliOptions& opt, const pss::ParseOptions::Animation& values) {
  pss::RunTimes times;
  const auto t0 = Clock::now();
  pss::ParseOptions popt = parse_options_for(opt);
  popt.animation = values;
  const pss::Scene scene = pss::load_scene_file(opt.scene, popt);
  end_debug_line();
  times.parse_seconds = seconds_since(t0);
  times.shape_setup_seconds = scene.seconds_shape_setup;
  for (const std::string& w : scene.warnings) std::cerr << w << "\n";

  pss::RenderStats stats;
  const pss::Image img = [&] {
    const pss::InterruptibleRender during_render;
    return pss::render(scene, render_options_for(opt), stats);
  }();
  // A signal after the last pixel row leaves a complete image: it is written as usual.
  if (!stats.completed) return finish_interrupted(opt, img, scene, stats, pss::interrupt_signal());

  for (const std::string& note : pss::render_notes(scene)) std::cerr << note << "\n";
  const auto t1 = Clock::now();
  write_image(opt, img, scene);
  times.write_seconds = seconds_since(t1);
  if (!opt.quiet) std::cerr << pss::stats_summary(stats, times);
  if (!opt.stats_file.empty()) pss::write_stats_json(opt.stats_file, stats, times);
  return 0;
}

int run(const pss::CliOptions& opt) {
  const std::vector<pss::Frame> frames = pss::animation_frames(opt.animation, opt.output);
  // Before the scene is read, so that an unwritable output is not found after a long render.
  pss::check_writable(frames.front().output);
  if (!opt.stats_file.empty()) pss::check_writable(opt.stats_file);
  for (const pss::Frame& f : frames) {
    pss::CliOptions frame_opt = opt;
    frame_opt.output = f.output;
    if (!opt.quiet && frames.size() > 1)
      std::cerr << "pssray: frame " << f.values.frame_number << " (clock " << f.values.clock << ") -> " << f.output << "\n";
    if (const int code = run_frame(frame_opt, f.values); code != 0) return code;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  pss::install_interrupt_handlers();
  pss::CliOptions opt;
  if (const auto code = pss::parse_command_line(argc, argv, opt)) return *code;
  try {
    return run(opt);
  } catch (const pss::SceneError& e) {
    end_debug_line();
    std::cerr << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "pssray: error: " << e.what() << "\n";
  }
  return kExitSceneError;
}
