// Built-ins beyond arithmetic, each as POV-Ray 3.7 gives it (measured with `#debug` in
// POV-Ray 3.7): the animation constants, seed / rand with POV-Ray's generator, the string
// functions strupr strlwr substr vstr asc strcmp file_exists, vaxis_rotate, the bitwise
// functions, the inverse hyperbolic functions and vturbulence.
#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdio>

#include "core/texture/noise.h"
#include "parser/evaluator.h"
#include "parser/language/random.h"

namespace pss {

namespace {

void want(const Expr& e, size_t lo, size_t hi) {
  const size_t n = e.args.size();
  if (n >= lo && n <= hi) return;
  const std::string count = lo == hi ? std::to_string(lo) : hi == SIZE_MAX ? std::to_string(lo) + " or more"
                                                                           : std::to_string(lo) + " to " + std::to_string(hi);
  throw_error(e.loc, "'" + e.text + "' takes " + count + " argument" + (hi == 1 ? "" : "s") + ", found " +
                         std::to_string(n));
}

// A float as a C int the way POV-Ray converts it (truncated; out of range gives INT_MIN).
long long as_int(double v) {
  if (!(v > -2147483649.0 && v < 2147483648.0)) return INT_MIN;
  return static_cast<int>(v);
}

}  // namespace

std::string povray_number_text(double v, int width, int prec) {
  if (std::isnan(v)) v = std::fabs(v);  // "nan", not glibc's "-nan"
  char buf[512];
  // POV-Ray: a negative width pads with zeros; a negative precision is printf's default (6).
  if (prec < 0) std::snprintf(buf, sizeof buf, width < 0 ? "%0*f" : "%*f", std::abs(width), v);
  else std::snprintf(buf, sizeof buf, width < 0 ? "%0*.*f" : "%*.*f", std::abs(width), prec, v);
  return buf;
}

std::optional<Value> Evaluator::language_constant(const std::string& n) {
  const ParseOptions::Animation& a = options_.animation;
  if (n == "clock") return Value::number(a.clock);
  if (n == "clock_delta") return Value::number(a.clock_delta);
  if (n == "clock_on") return Value::number(a.clock_on ? 1 : 0);
  if (n == "frame_number") return Value::number(a.frame_number);
  if (n == "initial_frame") return Value::number(a.initial_frame);
  if (n == "final_frame") return Value::number(a.final_frame);
  if (n == "initial_clock") return Value::number(a.initial_clock);
  if (n == "final_clock") return Value::number(a.final_clock);
  return std::nullopt;
}

std::optional<Value> Evaluator::language_call(const Expr& e) {
  const std::string& n = e.text;
  auto f = [&](size_t i) { return eval_float(*e.args[i]); };
  if (n == "seed") {  // a new stream; its value is the stream's number (0, 1, ...), as POV-Ray
    want(e, 1, 1);
    if (random_streams_.size() >= 1000000) throw_error(e.loc, "more than 1000000 seed() streams");
    random_streams_.push_back(povray_seed_state(f(0)));
    return Value::number(static_cast<double>(random_streams_.size() - 1));
  }
  if (n == "rand") {
    want(e, 1, 1);
    const long long s = as_int(f(0));
    if (s < 0 || s >= static_cast<long long>(random_streams_.size()))
      throw_error(e.args[0]->loc, "rand() needs a stream made by seed() (" + std::to_string(random_streams_.size()) +
                                      " made so far)");
    return Value::number(povray_rand(random_streams_[static_cast<size_t>(s)]));
  }
  if (n == "bitwise_and" || n == "bitwise_or" || n == "bitwise_xor") {
    want(e, 2, SIZE_MAX);
    long long r = as_int(f(0));
    for (size_t i = 1; i < e.args.size(); ++i) {
      const long long b = as_int(f(i));
      r = n == "bitwise_and" ? (r & b) : n == "bitwise_or" ? (r | b) : (r ^ b);
    }
    return Value::number(static_cast<double>(static_cast<int>(r)));
  }
  if (n == "asinh" || n == "acosh" || n == "atanh") {
    want(e, 1, 1);
    const double a = f(0);
    return Value::number(n == "asinh" ? std::asinh(a) : n == "acosh" ? std::acosh(a) : std::atanh(a));
  }
  if (n == "vaxis_rotate") {  // v rotated about axis by degrees, the sense of vrotate (measured)
    want(e, 3, 3);
    const Vec3 v = eval_vec3(*e.args[0]), axis = eval_vec3(*e.args[1]);
    if (axis.norm() == 0) throw_error(e.args[1]->loc, "vaxis_rotate() axis is a zero vector");
    const double rad = f(2) * kPi / 180.0;
    const Vec3 r = Eigen::AngleAxisd(rad, axis.normalized()).toRotationMatrix() * v;
    return Value::vec({r.x(), r.y(), r.z()});
  }
  if (n == "vturbulence") {  // vturbulence(Lambda, Omega, Octaves, P): turbulence's displacement
    want(e, 4, 4);           // at P, from our noise (POV-Ray's statistics, not its exact values)
    Turbulence t;
    t.lambda = f(0);
    t.omega = f(1);
    const double octaves = f(2);
    if (std::isnan(octaves)) throw_error(e.args[2]->loc, "vturbulence() octaves must be a number");
    t.octaves = static_cast<int>(std::clamp(octaves, 1.0, 10.0));  // as warp { octaves }
    const Vec3 d = noise::dturbulence(eval_vec3(*e.args[3]), t, noise_generator_);
    return Value::vec({d.x(), d.y(), d.z()});
  }
  return language_string_call(e);
}

std::optional<Value> Evaluator::language_string_call(const Expr& e) {
  const std::string& n = e.text;
  auto f = [&](size_t i) { return eval_float(*e.args[i]); };
  auto s = [&](size_t i) { return eval_string(*e.args[i]); };
  if (n == "strupr" || n == "strlwr") {
    want(e, 1, 1);
    std::string r = s(0);
    for (char& c : r)
      c = static_cast<char>(n == "strupr" ? std::toupper(static_cast<unsigned char>(c))
                                          : std::tolower(static_cast<unsigned char>(c)));
    return Value::string(r);
  }
  if (n == "substr") {  // substr(S, start (1-based), length)
    want(e, 3, 3);
    const std::string r = s(0);
    const double start = f(1), len = f(2);
    if (!(start >= 1 && len >= 0 && start - 1 + len <= static_cast<double>(r.size())))
      throw_error(e.loc, "substr() of a string of " + std::to_string(r.size()) +
                             " characters needs 1 <= start and start + length - 1 <= " + std::to_string(r.size()) +
                             ", found start " + povray_number_text(start, 0, -1) + ", length " +
                             povray_number_text(len, 0, -1));
    return Value::string(r.substr(static_cast<size_t>(start) - 1, static_cast<size_t>(len)));
  }
  if (n == "asc") {  // the code of the first character; 0 for ""
    want(e, 1, 1);
    const std::string r = s(0);
    return Value::number(r.empty() ? 0 : static_cast<unsigned char>(r[0]));
  }
  if (n == "strcmp") {  // the difference of the first characters that differ (C's strcmp)
    want(e, 2, 2);
    const std::string a = s(0), b = s(1);
    size_t i = 0;
    while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
    const int ca = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const int cb = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    return Value::number(ca - cb);
  }
  if (n == "file_exists") {  // only files the scene may read count (parser/file_access.h)
    want(e, 1, 1);
    return Value::number(find_file(s(0), dirs_.back(), "file").path.empty() ? 0 : 1);
  }
  if (n == "vstr") return vstr_call(e);
  return std::nullopt;
}

// vstr(N, V, separator, width, precision): N (2 to 5) components of V, each as str() gives it.
Value Evaluator::vstr_call(const Expr& e) {
  auto f = [&](size_t i) { return eval_float(*e.args[i]); };
  want(e, 5, 5);
  const double count = f(0);
  if (!(count >= 2 && count <= 5)) throw_error(e.args[0]->loc, "vstr() takes 2 to 5 components");
  const Value v = eval(*e.args[1]);
  if (v.kind != ValueKind::Float && v.kind != ValueKind::Vector && v.kind != ValueKind::Color)
    throw_error(e.args[1]->loc, std::string("vstr() needs a vector, found ") + kind_name(v.kind));
  const std::string sep = eval_string(*e.args[2]);
  const double width = f(3), prec = f(4);
  if (!(std::abs(width) <= 100 && std::abs(prec) <= 100))
    throw_error(e.loc, "vstr() width and precision must be from -100 to 100");
  std::string r;
  for (size_t i = 0; i < static_cast<size_t>(count); ++i) {
    const double c = i < v.v.size() ? v.v[i] : 0.0;  // a float fills the first component (measured)
    if (i > 0) r += sep;
    r += povray_number_text(c, static_cast<int>(width), static_cast<int>(prec));
  }
  return Value::string(r);
}

}  // namespace pss
