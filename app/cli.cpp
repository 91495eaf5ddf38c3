#include "app/cli.h"

#include <cctype>
#include <stdexcept>

namespace pss {

namespace {

bool starts_with_ci(const std::string& s, const std::string& prefix) {
  if (s.size() < prefix.size()) return false;
  for (size_t i = 0; i < prefix.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(s[i])) != prefix[i]) return false;
  return true;
}

}  // namespace

std::vector<std::string> translate_povray_args(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (const std::string& arg : args) {
    const bool plus = !arg.empty() && arg[0] == '+';
    // A POV-Ray switch starts with +, or with - for the switches it turns off (-D, -V, -A).
    // -W and -H are our own short options for the size, so they are not POV-Ray's here.
    const bool minus_pov = arg.size() >= 2 && arg[0] == '-' && std::string("DVAdva").find(arg[1]) != std::string::npos &&
                           (arg.size() == 2 || std::isdigit(static_cast<unsigned char>(arg[2])) || arg[2] == '.');
    if (!plus && !minus_pov) {
      out.push_back(arg);
      continue;
    }
    const std::string body = arg.substr(1);
    if (starts_with_ci(body, "WT")) {
      out.insert(out.end(), {"--threads", body.substr(2)});
    } else if (starts_with_ci(body, "I") && plus) {
      out.push_back(body.substr(1));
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
