#include "app/ini_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace pss {

namespace {

constexpr int kMaxIniDepth = 10;  // POV-Ray's limit

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trimmed(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// A line without its `; comment` (a ';' inside quotes stays).
std::string without_comment(const std::string& line) {
  char quote = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) quote = c == quote ? 0 : quote;
    else if (c == '"' || c == '\'') quote = c;
    else if (c == ';') return line.substr(0, i);
  }
  return line;
}

std::string unquoted(const std::string& v) {
  if (v.size() >= 2 && (v[0] == '"' || v[0] == '\'') && v.back() == v[0]) return v.substr(1, v.size() - 2);
  return v;
}

// Keys that only steer POV-Ray's display, console, pauses or abort checks: nothing to do here.
bool is_ignored_key(const std::string& k) {
  static const char* const keys[] = {"pause_when_done", "test_abort", "test_abort_count", "display", "verbose",
                                     "warning_console", "statistic_console", "render_console", "debug_console",
                                     "fatal_console", "all_console", "antialias_depth", "draw_vistas",
                                     "preview_start_size", "preview_end_size"};
  return std::find(std::begin(keys), std::end(keys), k) != std::end(keys);
}

bool ini_bool(const std::string& v, const std::string& where) {
  const std::string l = lower(v);
  if (l == "on" || l == "true" || l == "yes" || l == "1") return true;
  if (l == "off" || l == "false" || l == "no" || l == "0") return false;
  throw std::invalid_argument(where + ": expected on or off, found '" + v + "'");
}

struct IniReader {
  std::filesystem::path folder;
  std::vector<std::string> out;
  bool aa_given = false, aa_on = false;
  std::string aa_threshold;

  void option(const std::string& key, const std::string& value, const std::string& where);
  void finish() {
    if (aa_given) out.push_back(aa_on ? "+A" + aa_threshold : "-A");  // a threshold alone: AA stays off
  }
};

void IniReader::option(const std::string& key, const std::string& value, const std::string& where) {
  static const std::map<std::string, std::string> switches = {
      {"output_file_name", "+O"},   {"width", "+W"},           {"height", "+H"},
      {"initial_frame", "+KFI"},    {"final_frame", "+KFF"},   {"initial_clock", "+KI"},
      {"final_clock", "+KF"},       {"subset_start_frame", "+SF"}, {"subset_end_frame", "+EF"},
      {"clock", "+K"},              {"library_path", "+L"}};
  const std::string k = lower(key);
  if (k == "input_file_name") {
    const std::filesystem::path p(value);
    out.push_back("+I" + (p.is_absolute() ? p : folder / p).string());
  } else if (auto s = switches.find(k); s != switches.end()) {
    out.push_back(s->second + value);
  } else if (k == "antialias") {
    aa_given = true;
    aa_on = ini_bool(value, where);
  } else if (k == "antialias_threshold") {
    aa_threshold = value;
  } else if (k == "cyclic_animation") {
    out.push_back(ini_bool(value, where) ? "+KC" : "-KC");
  } else if (k == "declare") {
    out.push_back("Declare=" + value);
  } else if (k == "output_file_type") {
    const std::string t = lower(value);
    if (t != "n" && t != "e") throw std::invalid_argument(where + ": Output_File_Type '" + value + "' is not supported (N: PNG, E: OpenEXR)");
    out.push_back(t == "n" ? "+FN" : "+FE");
  } else if (!is_ignored_key(k)) {
    throw std::invalid_argument(where + ": unsupported ini option '" + key + "'");
  }
}

}  // namespace

bool is_ini_argument(const std::string& arg) {
  const std::string l = lower(arg);
  const size_t bracket = l.find('[');
  const std::string file = bracket == std::string::npos ? l : l.substr(0, bracket);
  return file.size() > 4 && file.compare(file.size() - 4, 4, ".ini") == 0 &&
         (bracket == std::string::npos || l.back() == ']');
}

std::vector<std::string> ini_arguments(const std::string& arg, int depth) {
  if (depth >= kMaxIniDepth) throw std::invalid_argument(arg + ": ini files nested more than 10 deep");
  const size_t bracket = arg.find('[');
  const std::string path = bracket == std::string::npos ? arg : arg.substr(0, bracket);
  const std::string section = bracket == std::string::npos ? "" : lower(arg.substr(bracket + 1, arg.size() - bracket - 2));
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot read ini file");
  IniReader r;
  r.folder = std::filesystem::path(path).parent_path();
  std::string current;  // the section the lines belong to ("" before the first label)
  std::string raw;
  for (int line_no = 1; std::getline(in, raw); ++line_no) {
    const std::string where = path + ":" + std::to_string(line_no);
    const std::string line = trimmed(without_comment(raw));
    if (line.empty()) continue;
    if (line[0] == '[') {
      if (line.back() != ']') throw std::invalid_argument(where + ": a section label needs its ']'");
      current = lower(trimmed(line.substr(1, line.size() - 2)));
      continue;
    }
    if (current != section) continue;
    if (line[0] == '+' || line[0] == '-') {  // switches, several to a line
      std::istringstream words(line);
      for (std::string w; words >> w;) r.out.push_back(w);
    } else if (const size_t eq = line.find('='); eq != std::string::npos) {
      r.option(trimmed(line.substr(0, eq)), unquoted(trimmed(line.substr(eq + 1))), where);
    } else {  // a nested ini file, ".ini" assumed
      std::filesystem::path nested(line);
      if (!nested.has_extension()) nested += ".ini";
      if (nested.is_relative()) nested = r.folder / nested;
      for (std::string& a : ini_arguments(nested.string(), depth + 1)) r.out.push_back(std::move(a));
    }
  }
  r.finish();
  return r.out;
}

}  // namespace pss
