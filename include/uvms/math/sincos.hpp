#pragma once
/// \file
/// Sines and cosines of four angles at once, in vector arithmetic (the joint angles of
/// forward_kinematics): Cody-Waite reduction by π/2 with a three-part constant, then Taylor
/// polynomials on [−π/4, π/4]. Within about one ulp of std::sin and std::cos (relative error
/// below 2 ε, tests/math/sincos_test.cpp); angles of magnitude 10⁶ rad or more, infinities and
/// NaN take std::sin and std::cos.

#include <Eigen/Core>
#include <cmath>

namespace uvms {

/// s = sin x, c = cos x, elementwise, for N angles (N a multiple of four: AVX-sized vectors,
/// whose square roots and roundings are exact in Eigen).
template <int N>
[[gnu::always_inline]] inline void sin_cos(const Eigen::Array<double, N, 1>& x,
                                           Eigen::Array<double, N, 1>& s,
                                           Eigen::Array<double, N, 1>& c) {
  using Angles = Eigen::Array<double, N, 1>;
  if (!(x.abs().maxCoeff() < 1.0e6)) {
    for (int i = 0; i < N; ++i) {
      s[i] = std::sin(x[i]);
      c[i] = std::cos(x[i]);
    }
    return;
  }
  // x = n π/2 + r with |r| ≤ π/4: π/2 = C1 + C2 + C3, C1 and C2 of 33 bits, so that n C1 and
  // n C2 are exact for |n| < 2²⁰ and the two first subtractions lose nothing
  constexpr double kTwoOverPi = 0.6366197723675814;
  constexpr double C1 = 1.5707963267341256, C2 = 6.077100506303966e-11, C3 = 2.0222662487959506e-21;
  const Angles n = (x * kTwoOverPi).rint();
  const Angles r = ((x - n * C1) - n * C2) - n * C3;
  const Angles z = r * r;
  // sin r = r + r z P(z), cos r = 1 + z Q(z), Taylor series to r¹⁷ and r¹⁶ (the next terms are
  // below 10⁻¹⁸ at π/4), by Horner's rule
  constexpr double kP[8] = {
      -1.0 / 6,        1.0 / 120,        -1.0 / 5040,          1.0 / 362880,
      -1.0 / 39916800, 1.0 / 6227020800, -1.0 / 1307674368000, 1.0 / 355687428096000};
  constexpr double kQ[8] = {
      -1.0 / 2,       1.0 / 24,        -1.0 / 720,         1.0 / 40320,
      -1.0 / 3628800, 1.0 / 479001600, -1.0 / 87178291200, 1.0 / 20922789888000};
  Angles P = Angles::Constant(kP[7]), Q = Angles::Constant(kQ[7]);
  for (int k = 6; k >= 0; --k) {
    P = kP[k] + z * P;
    Q = kQ[k] + z * Q;
  }
  const Angles sr = r + r * z * P;
  const Angles cr = 1.0 + z * Q;
  // quadrant q = n mod 4: (sin, cos) = (sr, cr), (cr, −sr), (−sr, −cr), (−cr, sr), chosen by
  // weights and signs that are exactly 0 or ±1 (vector arithmetic, no branches)
  const Angles q = n - 4.0 * (0.25 * n).floor();
  const Angles odd = q - 2.0 * (0.5 * q).floor(), even = 1.0 - odd;
  const Angles half = (0.5 * (q + 1.0)).floor();  // 0, 1, 1, 2
  const Angles sign_s = 1.0 - 2.0 * (0.5 * q).floor();
  const Angles sign_c = 1.0 - 2.0 * (half - 2.0 * (0.5 * half).floor());
  s = sign_s * (even * sr + odd * cr);
  c = sign_c * (even * cr + odd * sr);
}

}  // namespace uvms
