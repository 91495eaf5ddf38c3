// The iteration of julia_fractal: h(n+1) = f(h(n)) + p in one of POV-Ray's two 4-D algebras
// (r3_4 "Julia Fractal"), with the derivative the surface normal needs.
//
// Quaternions: the usual non-commutative algebra (ij = k, jk = i, ki = j, ii = jj = kk = -1).
// Hypercomplex numbers: the commutative algebra of the manual's table (ij = k, jk = -i,
// ki = -j, ii = jj = -1; the table's "kk = -1" contradicts its own "ijk = 1" - commutativity
// gives kk = iijj = +1, and POV-Ray's renders measure kk = +1). It splits into two complex
// planes: h = a + bi + cj + dk is z1 e1 + z2 e2 with z1 = (a - d) + (b + c)i,
// z2 = (a + d) + (b - c)i and the idempotents e1 = (1 - k)/2, e2 = (1 + k)/2, so a complex
// function applies to z1 and z2 separately ("generalised in a uniform way", as the manual
// says) and |h|^2 = (|z1|^2 + |z2|^2) / 2.
#pragma once

#include <array>
#include <complex>

namespace pss {

using Quat = std::array<double, 4>;  // <1, i, j, k> components, POV-Ray's <x, y, z, w> order

enum class JuliaAlgebra { Quaternion, Hypercomplex };

// The function keywords, in the order of julia_function_names().
enum class JuliaFunction {
  Sqr, Cube, Exp, Reciprocal, Sin, Asin, Sinh, Asinh, Cos, Acos, Cosh, Acosh, Tan, Atan, Tanh, Atanh, Ln, Pwr
};
constexpr int kJuliaFunctionCount = 18;
// "sqr", "cube", ... "pwr": the keyword of each JuliaFunction (the one list of them).
const char* const* julia_function_names();

struct JuliaIteration {
  JuliaAlgebra algebra = JuliaAlgebra::Quaternion;
  JuliaFunction function = JuliaFunction::Sqr;
  Quat p{0, 0, 0, 0};
  std::complex<double> power{2, 0};  // pwr(X, Y): X + iY
  int max_iteration = 20;
  double bailout2 = 4;  // the squared escape radius

  // POV-Ray's inside test: none of h(0) .. h(max_iteration - 1) leaves the escape sphere.
  bool inside(const Quat& h0) const;
  // The gradient of |h(max_iteration)|^2 along the three given 4-D directions (POV-Ray's
  // normal, measured with trace(): it iterates max_iteration times even where an earlier
  // iterate reached the escape radius). False when the orbit overflows.
  bool gradient(const Quat& h0, const Quat (&dirs)[3], double (&g)[3]) const;

 private:
  Quat step(const Quat& h) const;
  bool quaternion_gradient(const Quat& h0, const Quat (&dirs)[3], double (&g)[3]) const;
  bool hypercomplex_gradient(const Quat& h0, const Quat (&dirs)[3], double (&g)[3]) const;
};

// One complex function of the hypercomplex iteration and its derivative at z.
std::complex<double> julia_complex(JuliaFunction f, std::complex<double> z, std::complex<double> power,
                                   std::complex<double>* derivative);

}  // namespace pss
