// Expression evaluation: floats, vectors and colours with POV-Ray's promotion rules (a float
// meets a vector component-wise), built-in constants and functions.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>

#include "parser/evaluator.h"
#include "parser/function/compile_function.h"
#include "parser/grammar.h"

namespace pss {

namespace {

bool numeric(const Value& v) {
  return v.kind == ValueKind::Float || v.kind == ValueKind::Vector || v.kind == ValueKind::Color;
}

void require_numeric(const Value& v, const FileLoc& loc, const std::string& op) {
  if (!numeric(v))
    throw_error(loc, "expected a float or vector operand of '" + op + "', found " + kind_name(v.kind));
}

constexpr size_t kMaxStringLength = 1000000;

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";  // not glibc's "-nan" for sqrt(-1)
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// A float argument that must be a whole number in lo..hi (a NaN or huge value would make the
// int conversion undefined, a huge str() precision would print gigabytes).
int int_arg(double v, int lo, int hi, const FileLoc& loc, const std::string& what) {
  if (!(v >= lo && v <= hi))
    throw_error(loc, what + " must be a finite number from " + std::to_string(lo) + " to " +
                         std::to_string(hi) + ", found " + format_number(v));
  return static_cast<int>(v);
}

double apply_op(const std::string& op, double a, double b) {
  if (op == "+") return a + b;
  if (op == "-") return a - b;
  if (op == "*") return a * b;
  if (op == "/") return b == 0 ? kInfinity : a / b;  // POV-Ray renders 1/0 (with a warning)
  if (op == "<") return a < b;
  if (op == "<=") return a <= b;
  if (op == ">") return a > b;
  if (op == ">=") return a >= b;
  if (op == "=") return a == b;
  if (op == "!=") return a != b;
  if (op == "&") return (a != 0) && (b != 0);
  return (a != 0) || (b != 0);  // "|"
}

// The component a member name selects, or -1.
int member_index(const std::string& m) {
  if (m == "x" || m == "u" || m == "red") return 0;
  if (m == "y" || m == "v" || m == "green") return 1;
  if (m == "z" || m == "blue") return 2;
  if (m == "t" || m == "filter") return 3;
  if (m == "transmit") return 4;
  return -1;
}

}  // namespace

double Evaluator::to_float(const Value& v, const FileLoc& loc) {
  if (v.kind != ValueKind::Float) throw_error(loc, std::string("expected a float, found ") + kind_name(v.kind));
  return v.v[0];
}

// POV-Ray (measured): a 2-component vector is promoted with z = 0 (`translate <-3, 5.5>`);
// a vector of 4 or 5 components is a colour there and an error.
Vec3 Evaluator::to_vec3(const Value& v, const FileLoc& loc) {
  if (v.kind == ValueKind::Float) return Vec3::Constant(v.v[0]);
  if (v.kind == ValueKind::Vector && v.v.size() == 2) return {v.v[0], v.v[1], 0.0};
  if (v.kind == ValueKind::Vector || v.kind == ValueKind::Color) {
    if (v.v.size() != 3 && v.kind == ValueKind::Vector)
      throw_error(loc, "expected a 3-component vector, found a " + std::to_string(v.v.size()) + "-component vector");
    return {v.v[0], v.v[1], v.v[2]};
  }
  throw_error(loc, std::string("expected a vector, found ") + kind_name(v.kind));
}

Value Evaluator::eval_coefficients(const Expr& e) {
  Value v = eval(e);
  if (v.kind != ValueKind::Vector) throw_error(e.loc, std::string("expected a coefficient vector <A1, A2, ...>, found ") + kind_name(v.kind));
  for (double c : v.v)
    if (!std::isfinite(c)) throw_error(e.loc, "coefficients must be finite");
  return v;
}

Color Evaluator::to_color(const Value& v, const FileLoc& loc) {
  Color c;
  if (v.kind == ValueKind::Float) {  // POV-Ray: `color 0.5` sets all five components
    c.rgb = RGB::Constant(v.v[0]);
    c.filter = c.transmit = v.v[0];
    return c;
  }
  if (v.kind != ValueKind::Vector && v.kind != ValueKind::Color)
    throw_error(loc, std::string("expected a colour, found ") + kind_name(v.kind));
  if (v.v.size() < 3) throw_error(loc, "expected a colour, found a 2-component vector");
  c.rgb = RGB(v.v[0], v.v[1], v.v[2]);
  if (v.v.size() > 3) c.filter = v.v[3];
  if (v.v.size() > 4) c.transmit = v.v[4];
  return c;
}

double Evaluator::eval_float(const Expr& e) { return to_float(eval(e), e.loc); }
Vec3 Evaluator::eval_vec3(const Expr& e) { return to_vec3(eval(e), e.loc); }
Color Evaluator::eval_color(const Expr& e) { return to_color(eval(e), e.loc); }

std::string Evaluator::eval_string(const Expr& e) {
  Value v = eval(e);
  if (v.kind != ValueKind::String) throw_error(e.loc, std::string("expected a string, found ") + kind_name(v.kind));
  return v.s;
}

Value Evaluator::eval(const Expr& e) {
  const EvalDepthGuard guard(*this, e.loc);
  switch (e.kind) {
    case ExprKind::Number:
      return Value::number(e.number);
    case ExprKind::String:
      return Value::string(e.text);
    case ExprKind::Ident: {
      if (const Value* v = lookup(e.text)) return *v;
      bool found = false;
      Value b = eval_builtin(e, found);
      if (found) return b;
      throw_error(e.loc, "unknown identifier '" + e.text + "'");
    }
    case ExprKind::Vector: {
      std::vector<double> c;
      for (const auto& a : e.args) c.push_back(eval_float(*a));
      if (c.size() < 2) throw_error(e.loc, "a vector needs at least 2 components");
      return Value::vec(std::move(c));
    }
    case ExprKind::Unary: {
      Value v = eval(*e.args[0]);
      require_numeric(v, e.loc, e.text);
      for (double& c : v.v) c = e.text == "-" ? -c : e.text == "!" ? (c == 0 ? 1.0 : 0.0) : c;
      return v;
    }
    case ExprKind::Binary:
      return eval_binary(e);
    case ExprKind::Ternary:
      return eval_float(*e.args[0]) != 0 ? eval(*e.args[1]) : eval(*e.args[2]);
    case ExprKind::Call:
      return eval_call(e);
    case ExprKind::Member: {
      Value v = eval(*e.args[0]);
      if (e.text == "gray" || e.text == "grey") {
        const Color c = to_color(v, e.loc);
        return Value::number(0.297 * c.rgb[0] + 0.589 * c.rgb[1] + 0.114 * c.rgb[2]);
      }
      const int i = member_index(e.text);
      if (i < 0) throw_error(e.loc, "unknown component '." + e.text + "'");
      if (v.kind != ValueKind::Vector && v.kind != ValueKind::Color)
        throw_error(e.loc, std::string("'." + e.text + "' needs a vector or colour, found ") + kind_name(v.kind));
      if (static_cast<size_t>(i) >= v.v.size())
        throw_error(e.loc, "a " + std::to_string(v.v.size()) + "-component vector has no '." + e.text + "'");
      return Value::number(v.v[static_cast<size_t>(i)]);
    }
    case ExprKind::Color:
      return eval_color_expr(e);
    case ExprKind::Function:
      return FunctionCompiler::compile(*this, e);
    case ExprKind::Array:
      return eval_array(e);
    case ExprKind::Index:
      return eval_index(e);
    case ExprKind::Block:
      if (e.block->word == kConditionalValue) return value_of_items(e.block->items, e.loc, e.text, e.text + " gets");
      return eval_declared_block(*e.block);
    case ExprKind::List:
      throw_error(e.loc, "an initializer list '{ ... }' belongs after 'array[...]'");
  }
  throw_error(e.loc, "cannot evaluate this expression");
}

// A chain a + b - c ... is a tree leaning left as deep as the chain is long (a flat sum of
// 250 000 terms is legitimate): it is evaluated along its left spine in a loop, so only the
// right operands (whose depth the parser bounds) recurse.
Value Evaluator::eval_binary(const Expr& e) {
  std::vector<const Expr*> spine;
  const Expr* leftmost = &e;
  while (leftmost->kind == ExprKind::Binary) {
    spine.push_back(leftmost);
    leftmost = leftmost->args[0].get();
  }
  Value acc = eval(*leftmost);
  for (auto op = spine.rbegin(); op != spine.rend(); ++op) acc = binary_op(**op, acc, eval(*(*op)->args[1]));
  return acc;
}

Value Evaluator::binary_op(const Expr& e, const Value& a, const Value& b) {
  require_numeric(a, e.args[0]->loc, e.text);
  require_numeric(b, e.args[1]->loc, e.text);
  if (e.text == "/")
    for (double c : b.v)
      if (c == 0) {
        warn(e.loc, "divide by zero");
        break;
      }
  if (a.kind == ValueKind::Float && b.kind == ValueKind::Float)
    return Value::number(apply_op(e.text, a.v[0], b.v[0]));
  // Promote: a float becomes a vector of the other's size; vectors pad with zeros.
  Value r = a.kind == ValueKind::Float ? b : a;
  if (a.kind == ValueKind::Color || b.kind == ValueKind::Color) r.kind = ValueKind::Color;
  const size_t n = std::max(a.v.size(), b.v.size());
  auto comp = [](const Value& v, size_t i) {
    return v.kind == ValueKind::Float ? v.v[0] : (i < v.v.size() ? v.v[i] : 0.0);
  };
  r.v.assign(r.kind == ValueKind::Color ? 5 : n, 0.0);
  for (size_t i = 0; i < r.v.size(); ++i) r.v[i] = apply_op(e.text, comp(a, i), comp(b, i));
  return r;
}

// colour -> [base] { modifier value }; components a modifier does not name keep their value.
Value Evaluator::eval_color_expr(const Expr& e) {
  size_t next = 0;
  Color c;
  if (e.has_base) c = to_color(eval(*e.args[next++]), e.args[0]->loc);
  for (const std::string& m : e.mod_words) {
    const Expr& arg = *e.args[next++];
    const Value v = eval(arg);
    auto comp = [&](size_t i) {
      if (v.kind == ValueKind::Float) return v.v[0];
      if (v.kind != ValueKind::Vector && v.kind != ValueKind::Color)
        throw_error(arg.loc, "expected a float or vector after '" + m + "', found " + kind_name(v.kind));
      if (i >= v.v.size())
        throw_error(arg.loc, "'" + m + "' needs a " + std::to_string(i + 1) + "-component vector");
      return v.v[i];
    };
    if (m == "red" || m == "green" || m == "blue" || m == "filter" || m == "transmit") {
      const double f = to_float(v, arg.loc);
      if (m == "red") c.rgb[0] = f;
      else if (m == "green") c.rgb[1] = f;
      else if (m == "blue") c.rgb[2] = f;
      else if (m == "filter") c.filter = f;
      else c.transmit = f;
      continue;
    }
    c.rgb = RGB(comp(0), comp(1), comp(2));
    if (m == "rgb") {
      c.filter = c.transmit = 0;
    } else if (m == "rgbf") {
      c.filter = comp(3);
      c.transmit = 0;
    } else if (m == "rgbt") {
      c.filter = 0;
      c.transmit = comp(3);
    } else {  // rgbft
      c.filter = comp(3);
      c.transmit = comp(4);
    }
  }
  return Value::color(c);
}

Value Evaluator::eval_builtin(const Expr& e, bool& found) {
  found = true;
  const std::string& n = e.text;
  if (n == "x") return Value::vec({1, 0, 0});
  if (n == "y") return Value::vec({0, 1, 0});
  if (n == "z") return Value::vec({0, 0, 1});
  if (n == "t") return Value::vec({0, 0, 0, 1});
  if (n == "u") return Value::vec({1, 0});
  if (n == "v") return Value::vec({0, 1});
  if (n == "pi") return Value::number(kPi);
  if (n == "true" || n == "yes" || n == "on") return Value::number(1);
  if (n == "false" || n == "no" || n == "off") return Value::number(0);
  if (n == "version") return Value::number(version_);
  if (std::optional<Value> v = language_constant(n)) return *v;
  if (n == "image_width") return Value::number(options_.image_width);
  if (n == "image_height") return Value::number(options_.image_height);
  found = false;
  return {};
}

namespace {

// "'name' takes lo to hi arguments, found n" unless lo <= n <= hi.
void want_args(const Expr& e, size_t lo, size_t hi) {
  const size_t argc = e.args.size();
  if (argc >= lo && argc <= hi) return;
  const std::string count = lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi);
  throw_error(e.loc, "'" + e.text + "' takes " + count + " argument" + (hi == 1 ? "" : "s") + ", found " +
                         std::to_string(argc));
}

Value vec3_value(const Vec3& v) { return Value::vec({v.x(), v.y(), v.z()}); }

}  // namespace

// name(args...): a built-in function, else a macro giving a value.
Value Evaluator::eval_call(const Expr& e) {
  const std::string& n = e.text;
  if (std::optional<Value> v = math_call(e)) return *v;
  if (std::optional<Value> v = vector_call(e)) return *v;
  if (std::optional<Value> v = string_call(e)) return *v;
  if (std::optional<Value> v = array_call(e)) return *v;
  if (std::optional<Value> v = language_call(e)) return *v;
  if (std::optional<Value> v = object_query_call(e)) return *v;
  if (n == "select") {
    want_args(e, 3, 4);
    const double s = eval_float(*e.args[0]);
    if (e.args.size() == 3) return s < 0 ? eval(*e.args[1]) : eval(*e.args[2]);
    return s < 0 ? eval(*e.args[1]) : s == 0 ? eval(*e.args[2]) : eval(*e.args[3]);
  }
  if (n == "defined") {
    want_args(e, 1, 1);
    const Expr& a = *e.args[0];
    if (a.kind == ExprKind::Index) {  // defined(A[i]): is the element given
      Value holder;
      return Value::number(indexed_slot(a, holder) ? 1 : 0);
    }
    if (a.kind != ExprKind::Ident) throw_error(a.loc, "defined() needs an identifier");
    return Value::number(lookup(a.text) ? 1 : 0);
  }
  if (is_reserved(n)) throw_error(e.loc, "unsupported function '" + n + "'");
  if (const Value* m = lookup(n)) {
    if (m->kind == ValueKind::Macro) return macro_value(e, *m->macro);
    if (m->kind == ValueKind::Function) return FunctionCompiler::call(*this, *m, e);
    if (m->kind == ValueKind::Spline) return spline_call(e, *m->spline);
    throw_error(e.loc, "'" + n + "' is " + kind_name(m->kind) + ", not a macro");
  }
  throw_error(e.loc, "unknown function or macro '" + n + "'");
}

// Float functions: sin .. degrees, atan, atan2, pow, mod, div, min, max.
std::optional<Value> Evaluator::math_call(const Expr& e) {
  const std::string& n = e.text;
  auto f = [&](size_t i) { return eval_float(*e.args[i]); };
  static const std::map<std::string, double (*)(double)> unary = {
      {"sin", [](double a) { return std::sin(a); }},   {"cos", [](double a) { return std::cos(a); }},
      {"tan", [](double a) { return std::tan(a); }},   {"asin", [](double a) { return std::asin(a); }},
      {"acos", [](double a) { return std::acos(a); }}, {"sinh", [](double a) { return std::sinh(a); }},
      {"cosh", [](double a) { return std::cosh(a); }}, {"tanh", [](double a) { return std::tanh(a); }},
      {"sqrt", [](double a) { return std::sqrt(a); }}, {"abs", [](double a) { return std::abs(a); }},
      {"floor", [](double a) { return std::floor(a); }}, {"ceil", [](double a) { return std::ceil(a); }},
      {"int", [](double a) { return std::trunc(a); }}, {"exp", [](double a) { return std::exp(a); }},
      {"log", [](double a) { return std::log10(a); }}, {"ln", [](double a) { return std::log(a); }},
      {"sqr", [](double a) { return a * a; }},
      {"radians", [](double a) { return a * kPi / 180.0; }},
      {"degrees", [](double a) { return a * 180.0 / kPi; }}};
  static const std::map<std::string, double (*)(double, double)> binary = {
      {"atan2", [](double a, double b) { return std::atan2(a, b); }},
      {"pow", [](double a, double b) { return std::pow(a, b); }},
      {"mod", [](double a, double b) { return std::fmod(a, b); }},
      {"div", [](double a, double b) { return std::trunc(a / b); }}};
  if (auto it = unary.find(n); it != unary.end()) {
    want_args(e, 1, 1);
    return Value::number(it->second(f(0)));
  }
  if (auto it = binary.find(n); it != binary.end()) {
    want_args(e, 2, 2);
    return Value::number(it->second(f(0), f(1)));
  }
  if (n == "atan") {
    want_args(e, 1, 2);
    return Value::number(e.args.size() == 1 ? std::atan(f(0)) : std::atan2(f(0), f(1)));
  }
  if (n == "min" || n == "max") {
    want_args(e, 1, 1000);
    double r = f(0);
    for (size_t i = 1; i < e.args.size(); ++i) r = n == "min" ? std::min(r, f(i)) : std::max(r, f(i));
    return Value::number(r);
  }
  return std::nullopt;
}

// Vector functions: vlength, vnormalize, vcross, vdot, vrotate.
std::optional<Value> Evaluator::vector_call(const Expr& e) {
  const std::string& n = e.text;
  auto vec = [&](size_t i) { return eval_vec3(*e.args[i]); };
  if (n == "vlength") {
    want_args(e, 1, 1);
    return Value::number(vec(0).norm());
  }
  if (n == "vnormalize") {
    want_args(e, 1, 1);
    const Vec3 a = vec(0);
    if (a.norm() == 0) throw_error(e.loc, "vnormalize of a zero vector");
    return vec3_value(a.normalized());
  }
  if (n == "vcross") {
    want_args(e, 2, 2);
    return vec3_value(vec(0).cross(vec(1)));
  }
  if (n == "vdot") {
    want_args(e, 2, 2);
    return Value::number(vec(0).dot(vec(1)));
  }
  if (n == "vrotate") {
    want_args(e, 2, 2);
    return vec3_value(Transform::rotate(vec(1)).point(vec(0)));
  }
  return std::nullopt;
}

// String functions: strlen, concat, chr, val, str.
std::optional<Value> Evaluator::string_call(const Expr& e) {
  const std::string& n = e.text;
  auto f = [&](size_t i) { return eval_float(*e.args[i]); };
  if (n == "strlen") {
    want_args(e, 1, 1);
    return Value::number(static_cast<double>(eval_string(*e.args[0]).size()));
  }
  if (n == "concat") {
    want_args(e, 1, 1000);
    std::string s;
    for (const auto& a : e.args) {
      s += eval_string(*a);
      if (s.size() > kMaxStringLength)
        throw_error(e.loc, "concat() result longer than " + std::to_string(kMaxStringLength) + " characters");
    }
    return Value::string(s);
  }
  if (n == "chr") {
    want_args(e, 1, 1);
    const int code = int_arg(f(0), 0, 255, e.args[0]->loc, "chr() character code");
    return Value::string(std::string(1, static_cast<char>(code)));
  }
  if (n == "val") {
    want_args(e, 1, 1);
    return Value::number(std::atof(eval_string(*e.args[0]).c_str()));
  }
  if (n == "str") {
    want_args(e, 3, 3);
    const double value = f(0);
    // POV-Ray-like bounds; the longest result is then about 310 digits + 100 decimals.
    const int width = int_arg(f(1), -100, 100, e.args[1]->loc, "str() width");
    const int prec = int_arg(f(2), -100, 100, e.args[2]->loc, "str() precision");
    return Value::string(povray_number_text(value, width, prec));
  }
  return std::nullopt;
}

}  // namespace pss
