// The fractal patterns (r3_4 "Fractal Pattern"): mandel and julia with exponents 2..33,
// magnet 1/2 in mandel and julia forms, interior and exterior colourings with their factors.
#include <cmath>
#include <complex>

#include "core/texture/patterns/patterns.h"

namespace pss {
namespace {

using Complex = std::complex<double>;

enum class Formula { Power, Magnet1, Magnet2 };

struct Colouring {
  int type;
  double factor;
};

Complex power(Complex z, int e) {
  Complex r = z;
  for (int i = 1; i < e; ++i) r *= z;
  return r;
}

Complex step(Formula f, Complex z, Complex c, int exponent) {
  switch (f) {
    case Formula::Power: return power(z, exponent) + c;
    case Formula::Magnet1: {
      const Complex q = (z * z + c - 1.0) / (2.0 * z + c - 2.0);
      return q * q;
    }
    case Formula::Magnet2: {
      const Complex c1 = c - 1.0, c2 = c - 2.0;
      const Complex q = (z * z * z + 3.0 * c1 * z + c1 * c2) / (3.0 * z * z + 3.0 * c2 * z + c1 * c2 + 1.0);
      return q * q;
    }
  }
  return z;
}

// Types 2..6 read the last orbit point; 1 is the escape count (exterior) or the smallest
// |z| of the orbit (interior).
double colour(const Colouring& col, bool exterior, int iterations, int max_iter, Complex last, double min_abs) {
  switch (col.type) {
    case 0: return col.factor;
    case 1: return exterior ? double(iterations) / double(max_iter) : col.factor * min_abs;
    case 2: return col.factor * last.real();
    case 3: return col.factor * last.imag();
    case 4: return col.factor * last.real() * last.real();
    case 5: return col.factor * last.imag() * last.imag();
    case 6: return col.factor * std::abs(last);
    case 7:
      return exterior && col.factor > 0 ? std::fmod(double(iterations), col.factor) / col.factor : 0;
    case 8:
      return exterior && col.factor > 0 ? std::fmod(double(iterations), col.factor + 1) / col.factor : 0;
  }
  return 0;
}

class Fractal final : public PatternFunction {
 public:
  Fractal(Formula f, bool julia, Complex c, int iterations, int exponent, Colouring in, Colouring out)
      : f_(f), julia_(julia), c_(c), max_(iterations), exponent_(exponent), in_(in), out_(out) {}
  double value(const Vec3& p, const PatternPoint&, const PatternModifiers&, ThreadContext&) const override {
    const Complex pt(p.x(), p.y());
    Complex z = julia_ ? pt : (f_ == Formula::Power ? pt : Complex(0, 0));
    const Complex c = julia_ ? c_ : pt;
    double min_abs = std::abs(z);
    const double bailout = f_ == Formula::Power ? 4.0 : 1e4;
    for (int i = 0; i < max_; ++i) {
      z = step(f_, z, c, exponent_);
      const double n2 = std::norm(z);
      if (!(n2 <= bailout)) return std::clamp(colour(out_, true, i, max_, z, min_abs), 0.0, 1.0);
      min_abs = std::min(min_abs, std::sqrt(n2));
    }
    return std::clamp(colour(in_, false, max_, max_, z, min_abs), 0.0, 1.0);
  }

 private:
  Formula f_;
  bool julia_;
  Complex c_;
  int max_, exponent_;
  Colouring in_, out_;
};

Colouring read_colouring(const PatternArgs& a, const char* name, int default_type) {
  const std::vector<double> v = a.numbers(name);
  Colouring c{default_type, 1.0};
  if (!v.empty()) c.type = int(v[0]);
  if (v.size() > 1) c.factor = v[1];
  if (c.type < 0 || c.type > 8) throw PatternError(std::string(name) + " type must be 0 to 8");
  if (c.type > 6 && std::string(name) == "interior") throw PatternError("interior type must be 0 to 6");
  return c;
}

int read_iterations(double v) {
  if (!(v >= 1) || v > 1e9) throw PatternError("fractal iterations must be 1 to 1e9");
  return int(v);
}

std::shared_ptr<const PatternFunction> make_fractal(const PatternArgs& a, Formula f, bool julia, const Vec3& c,
                                                   double iterations) {
  const int exponent = int(a.number("exponent", 2));
  if (exponent < 2 || exponent > 33) throw PatternError("fractal exponent must be 2 to 33");
  return std::make_shared<Fractal>(f, julia, Complex(c.x(), c.y()), read_iterations(iterations), exponent,
                                   read_colouring(a, "interior", 0), read_colouring(a, "exterior", 1));
}

}  // namespace

std::shared_ptr<const PatternFunction> make_mandel(const PatternArgs& a) {
  return make_fractal(a, Formula::Power, false, Vec3::Zero(), a.number("iterations", 0));
}
std::shared_ptr<const PatternFunction> make_julia(const PatternArgs& a) {
  return make_fractal(a, Formula::Power, true, a.vector("complex", Vec3::Zero()), a.number("iterations", 0));
}
// magnet TYPE mandel ITERATIONS | magnet TYPE julia COMPLEX, ITERATIONS
std::shared_ptr<const PatternFunction> make_magnet(const PatternArgs& a) {
  const int type = int(a.number("type", 0));
  if (type != 1 && type != 2) throw PatternError("magnet type must be 1 or 2");
  const Formula f = type == 1 ? Formula::Magnet1 : Formula::Magnet2;
  const std::string form = a.word("form");
  if (form == "mandel") return make_fractal(a, f, false, Vec3::Zero(), a.number("first", 0));
  if (form == "julia") {
    if (!a.has("second")) throw PatternError("magnet julia needs a complex number and an iteration count");
    return make_fractal(a, f, true, a.vector("first", Vec3::Zero()), a.number("second", 0));
  }
  throw PatternError("magnet needs mandel or julia after its type");
}

}  // namespace pss
