#include "app/cli.h"

#include "app/ini_file.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace pss {

namespace {

constexpr int kExitUsage = 2;

const char* kFooter = R"(POV-Ray style options are accepted too (case-insensitive, one per argument):
  +I<scene> +O<out> +W<n> +H<n> +A[threshold] -A +FN (PNG) +FE (OpenEXR) +WT<n>
  +L<include dir> -D (no display: ignored) -V (ignored)
  +KFI<n> +KFF<n> +KI<clock> +KF<clock> +SF<n> +EF<n> +KC -KC +K<clock> Declare=NAME=VALUE
  scene.ini or scene.ini[Section] or +Iscene.ini: POV-Ray's ini files (Input_File_Name, Width,
  Output_File_Name, Antialias, Antialias_Threshold, Initial_Frame, Final_Frame, Initial_Clock,
  Final_Clock, Subset_Start_Frame, Subset_End_Frame, Cyclic_Animation, Library_Path, Declare, ...)

An animation (final frame above the initial one) parses the scene afresh for each frame and
writes name01.png, name02.png, ... (as many digits as the final frame has), as POV-Ray does.

Output format follows the extension of -o (.png or .exr); the default output is the scene
name with .png. EXR files are half-float linear RGBA; --aov depth,normal adds Z (float)
and N.X/N.Y/N.Z layers. Files are written under a temporary name and renamed when complete;
the output folder is checked before the scene is read.

Include and data files are searched in the including file's folder, the -L folders,
POV-Ray's include folder (/usr/share/povray-3.7/include; --no-default-include drops it),
then the working directory. A scene reads only files under its own folder, the include
folders and the working directory (symbolic links resolved), plus any --allow-read folder,
and writes nothing but the files named here.

SIGINT or SIGTERM during the render stops it within a second and writes the pixels finished
so far (the rest black; --no-partial: nothing), then exits 130 or 143. A signal before or
during the write exits at once with nothing written.

Anti-aliasing (--aa T): one ray per pixel, then every pixel whose colour differs from its
left or top neighbour by at least T (POV-Ray's measure) is supersampled on a jittered 3x3
grid, as POV-Ray's method 1 does; the jitter is a hash of the position, so images are
identical whatever the thread count.

Exit codes: 0 success, 1 scene, data or output error, 2 usage error, 130 / 143 interrupted.)";

bool ends_with_ci(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i]) return false;
  return true;
}

bool starts_with_ci(const std::string& s, const std::string& prefix) {
  if (s.size() < prefix.size()) return false;
  for (size_t i = 0; i < prefix.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(s[i])) != prefix[i]) return false;
  return true;
}

void add_options(CLI::App& app, CliOptions& opt, std::string& format, std::string& input,
                 std::vector<std::string>& declares) {
  app.add_option("scene", opt.scene, "scene file (.pss or .pov)");
  // +I<scene> and an ini's Input_File_Name (hidden): the last one counts, as in POV-Ray, so
  // `pssray scene.ini +Iother.pov` renders other.pov. A bare scene name counts over them.
  app.add_option("--input", input, "scene file, as +I gives it")->group("");
  app.add_option("-o,--output", opt.output, "output image (.png or .exr)");
  app.add_option("-W,--width", opt.width, "image width in pixels (default 320)")->check(CLI::Range(1, 65536));
  app.add_option("-H,--height", opt.height, "image height in pixels (default 240)")->check(CLI::Range(1, 65536));
  app.add_option("--aa", opt.aa_threshold, "anti-aliasing threshold, e.g. 0.3 (default off)");
  app.add_option("-j,--threads", opt.threads, "render threads (default: all cores)")->check(CLI::Range(0, 1024));
  app.add_flag("-q,--quiet", opt.quiet, "no progress line and no summary");
  app.add_option("--stats", opt.stats_file, "write render statistics as JSON to this file");
  // Repeatable options take one value each time (allow_extra_args(false)): otherwise CLI11
  // would take the scene that follows `-L dir` as a second folder.
  app.add_option("--aov", opt.aovs, "extra EXR layers: depth, normal")
      ->delimiter(',')->allow_extra_args(false)->check(CLI::IsMember({"depth", "normal"}));
  app.add_option("-L,--include", opt.include_paths, "include / data search directory (repeatable)")->allow_extra_args(false);
  app.add_flag("--no-default-include", opt.no_default_include, "do not search POV-Ray's include folder");
  app.add_option("--allow-read", opt.allow_read, "let the scene read files under this folder too (repeatable)")
      ->allow_extra_args(false);
  app.add_option("--allow-write", opt.allow_write,
                 "let #fopen write and append files under this folder (repeatable; default: none)")
      ->allow_extra_args(false);
  app.add_flag("--no-partial", opt.no_partial, "when interrupted, write no image");
  AnimationOptions& a = opt.animation;
  app.add_option("--initial-frame", a.initial_frame, "first frame of an animation (+KFI, default 1)");
  app.add_option("--final-frame", a.final_frame, "last frame (+KFF, default 1: a still)");
  app.add_option("--initial-clock", a.initial_clock, "clock of the first frame (+KI, default 0)");
  app.add_option("--final-clock", a.final_clock, "clock of the last frame (+KF, default 1)");
  app.add_option("--subset-start", a.subset_start, "render frames from this one (+SF)");
  app.add_option("--subset-end", a.subset_end, "render frames up to this one (+EF)");
  app.add_option("--cyclic", a.cyclic, "cyclic animation: 1 or 0 (+KC, -KC)");
  app.add_option("--clock", a.clock, "a still's clock (+K)");
  app.add_option("--declare", declares, "NAME=VALUE: a global float declared before the scene (repeatable)")
      ->allow_extra_args(false);
  app.add_option("--format", format, "output format when -o has no known extension: png or exr")
      ->check(CLI::IsMember({"png", "exr"}));
  app.footer(kFooter);
}

// Declare=NAME=VALUE: NAME an identifier, VALUE a float (POV-Ray 3.7 declares floats only).
bool parse_declares(const std::vector<std::string>& declares, CliOptions& opt) {
  for (const std::string& d : declares) {
    const size_t eq = d.find('=');
    const std::string name = d.substr(0, eq);
    bool ok = eq != std::string::npos && !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0]));
    for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    size_t used = 0;
    double value = 0;
    try {
      if (ok) value = std::stod(d.substr(eq + 1), &used);
    } catch (const std::exception&) {
      ok = false;
    }
    if (!ok || used == 0 || used != d.size() - eq - 1) {
      std::cerr << "pssray: Declare=" << d << ": expected Declare=NAME=VALUE with a number as the value\n";
      return false;
    }
    opt.declares.emplace_back(name, value);
  }
  return true;
}

// The checks CLI11 cannot express; prints the message and returns false on a usage error.
bool check_options(CliOptions& opt, const std::string& format) {
  constexpr long kMaxPixels = 1L << 28;  // 16384 x 16384: beyond that the image buffers alone exceed 8 GiB
  if (long(opt.width) * long(opt.height) > kMaxPixels) {
    std::cerr << "pssray: " << opt.width << " x " << opt.height << " pixels is more than the limit of " << kMaxPixels << "\n";
    return false;
  }
  if (std::isnan(opt.aa_threshold)) {
    std::cerr << "pssray: --aa needs a number\n";
    return false;
  }
  if (opt.output.empty())
    opt.output = std::filesystem::path(opt.scene).filename().replace_extension(format == "exr" ? ".exr" : ".png").string();
  // POV-Ray's +Oname without an extension writes name.png (or the +F format's extension).
  if (!std::filesystem::path(opt.output).has_extension() && !opt.output.empty() && opt.output.back() != '/')
    opt.output += format == "exr" ? ".exr" : ".png";
  if (ends_with_ci(opt.output, ".exr") || ends_with_ci(opt.output, ".png")) {
    opt.exr = ends_with_ci(opt.output, ".exr");
  } else if (!format.empty()) {
    opt.exr = format == "exr";
  } else {
    std::cerr << "pssray: cannot tell the output format of '" << opt.output << "' (use .png or .exr)\n";
    return false;
  }
  if ((opt.want_depth() || opt.want_normal()) && !opt.exr) {
    std::cerr << "pssray: --aov needs OpenEXR output (-o name.exr)\n";
    return false;
  }
  return true;
}

// +KFI +KFF +KI +KF +SF +EF +KC +K: the GNU option, or "" when `body` is none of them.
std::string animation_switch(const std::string& body, bool plus) {
  if (starts_with_ci(body, "KC")) return "--cyclic";
  if (!plus) return "";
  static const std::pair<const char*, const char*> switches[] = {
      {"KFI", "--initial-frame"}, {"KFF", "--final-frame"}, {"KI", "--initial-clock"}, {"KF", "--final-clock"},
      {"SF", "--subset-start"},   {"EF", "--subset-end"},   {"K", "--clock"}};
  for (const auto& [pov, gnu] : switches)
    if (starts_with_ci(body, pov)) return gnu;
  return "";
}

}  // namespace

bool CliOptions::want_depth() const { return std::find(aovs.begin(), aovs.end(), "depth") != aovs.end(); }
bool CliOptions::want_normal() const { return std::find(aovs.begin(), aovs.end(), "normal") != aovs.end(); }

std::optional<int> parse_command_line(int argc, char** argv, CliOptions& opt) {
  CLI::App app{"pssray - ray tracer for POV-Ray scenes with point set surfaces", "pssray"};
  // An ini file and the command line may both set an option: the last one counts, as in POV-Ray.
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  std::string format, input;
  std::vector<std::string> declares;
  add_options(app, opt, format, input, declares);
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  try {
    args = translate_povray_args(args);
    std::reverse(args.begin(), args.end());  // CLI11 takes them in reverse order
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << "pssray: " << e.what() << "\n";
    return kExitUsage;
  }
  if (opt.scene.empty()) opt.scene = input;
  if (opt.scene.empty()) {
    std::cerr << "scene is required\nRun with --help for more information.\n";
    return kExitUsage;
  }
  if (!check_options(opt, format) || !parse_declares(declares, opt)) return kExitUsage;
  try {
    animation_frames(opt.animation, opt.output);
  } catch (const std::invalid_argument& e) {
    std::cerr << "pssray: " << e.what() << "\n";
    return kExitUsage;
  }
  return std::nullopt;
}

std::vector<std::string> translate_povray_args(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (const std::string& arg : args) {
    const bool plus = !arg.empty() && arg[0] == '+';
    if (is_ini_argument(plus && (arg.size() > 1 && (arg[1] == 'I' || arg[1] == 'i')) ? arg.substr(2) : arg)) {
      const std::vector<std::string> from_ini = translate_povray_args(ini_arguments(plus ? arg.substr(2) : arg));
      out.insert(out.end(), from_ini.begin(), from_ini.end());
      continue;
    }
    if (starts_with_ci(arg, "DECLARE=")) {
      out.insert(out.end(), {"--declare", arg.substr(8)});
      continue;
    }
    // A POV-Ray switch starts with +, or with - for the switches it turns off (-D, -V, -A).
    // -W and -H are our own short options for the size, so they are not POV-Ray's here.
    const bool minus_pov = (arg.size() >= 2 && arg[0] == '-' && std::string("DVAdva").find(arg[1]) != std::string::npos &&
                            (arg.size() == 2 || std::isdigit(static_cast<unsigned char>(arg[2])) || arg[2] == '.')) ||
                           (arg.size() == 3 && arg[0] == '-' && starts_with_ci(arg.substr(1), "KC"));
    if (!plus && !minus_pov) {
      out.push_back(arg);
      continue;
    }
    const std::string body = arg.substr(1);
    if (const std::string gnu = animation_switch(body, plus); !gnu.empty()) {
      if (gnu == "--cyclic") out.insert(out.end(), {gnu, plus ? "1" : "0"});
      else out.insert(out.end(), {gnu, body.substr(gnu == "--clock" ? 1 : 2 + (gnu == "--initial-frame" || gnu == "--final-frame"))});
    } else if (starts_with_ci(body, "WT")) {
      out.insert(out.end(), {"--threads", body.substr(2)});
    } else if (starts_with_ci(body, "I") && plus) {
      out.insert(out.end(), {"--input", body.substr(1)});
    } else if (starts_with_ci(body, "O") && plus) {
      out.insert(out.end(), {"--output", body.substr(1)});
    } else if (starts_with_ci(body, "W") && plus) {
      out.insert(out.end(), {"--width", body.substr(1)});
    } else if (starts_with_ci(body, "H") && plus) {
      out.insert(out.end(), {"--height", body.substr(1)});
    } else if (starts_with_ci(body, "A")) {
      if (plus) out.insert(out.end(), {"--aa", body.size() > 1 ? body.substr(1) : "0.3"});
      else out.insert(out.end(), {"--aa", "-1"});
    } else if (starts_with_ci(body, "FN") && plus) {
      out.insert(out.end(), {"--format", "png"});
    } else if (starts_with_ci(body, "FE") && plus) {
      out.insert(out.end(), {"--format", "exr"});
    } else if (starts_with_ci(body, "D")) {
      // Display on/off: pssray never opens a window.
    } else if (starts_with_ci(body, "V")) {
      // Verbose messages: our progress line is controlled by --quiet.
    } else if (starts_with_ci(body, "L") && plus) {
      out.insert(out.end(), {"--include", body.substr(1)});
    } else {
      throw std::invalid_argument("unknown POV-Ray option '" + arg + "'");
    }
  }
  return out;
}

}  // namespace pss
