// Quadratic drag: link strip theory (eq. 9-10) and the vehicle's face drag (design §3).
#include "uvms/hydrodynamics/drag.hpp"

#include <array>
#include <cmath>

namespace uvms {
namespace {

// 8-point Gauss-Legendre rule on [−1, 1]
constexpr std::array<double, 8> kGaussNodes = {
    -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
    0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kGaussWeights = {
    0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
    0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

// Gauss is used when the branch points of |w(x)| = sqrt(a (x − x*)² + m), x* ± i sqrt(m/a),
// lie outside the Bernstein ellipse ρ = 4 of [0, L] (8 points then err by about ρ^−16 ≈ 2e-10).
// Their distances to the ends are |w(0)|/|w1| and |w(L)|/|w1|, and the ellipse with foci at
// the ends is where the two distances add up to (ρ + 1/ρ) L/2.
constexpr double kEllipseSum = 0.5 * (4.0 + 0.25);

// K_n = ∫₀ᴸ xⁿ |w0 + x w1| dx for n = 0, 1, 2
void moments_of_speed(const Vec3& w0, const Vec3& w1, double L, double K[3]) {
  const double w0n = w0.norm(), wLn = (w0 + L * w1).norm(), a = w1.squaredNorm();
  if (w0n + wLn >= kEllipseSum * L * std::sqrt(a)) {
    // |w| is analytic well beyond [0, L]: Gauss-Legendre
    K[0] = K[1] = K[2] = 0.0;
    for (int k = 0; k < 8; ++k) {
      const double x = 0.5 * L * (1.0 + kGaussNodes[k]);
      const double f = 0.5 * L * kGaussWeights[k] * (w0 + x * w1).norm();
      K[0] += f;
      K[1] += x * f;
      K[2] += x * x * f;
    }
    return;
  }
  // closed form in t = x − x*, with |w|² = a t² + m (a > 0 here) and s = |w|:
  //   F0 = ½ [t s + (m/√a) asinh(√a t/√m)], F1 = s³/(3a), F2 = t s³/(4a) − m F0/(4a);
  // the two asinh differ by one log: asinh(√a t/√m) = log((√a t + s)/√m), and for t < 0,
  // √a t + s = m/(s − √a t) avoids the cancellation
  const double xs = -w0.dot(w1) / a;
  const double m = (w0 + xs * w1).squaredNorm();
  const double sa = std::sqrt(a);
  const double t_lo = -xs, t_hi = L - xs;
  const double s_lo = std::sqrt(a * t_lo * t_lo + m), s_hi = std::sqrt(a * t_hi * t_hi + m);
  double log_term = 0.0;
  if (m > 1e-30 * a * L * L) {
    auto g = [&](double t, double s) {
      const double u = sa * t;
      return u >= 0.0 ? u + s : m / (s - u);
    };
    log_term = (m / sa) * std::log(g(t_hi, s_hi) / g(t_lo, s_lo));
  }
  const double d0 = 0.5 * (t_hi * s_hi - t_lo * s_lo + log_term);
  const double c_lo = s_lo * s_lo * s_lo, c_hi = s_hi * s_hi * s_hi;
  const double d1 = (c_hi - c_lo) / (3.0 * a);
  const double d2 = (t_hi * c_hi - t_lo * c_lo) / (4.0 * a) - m * d0 / (4.0 * a);
  K[0] = d0;
  K[1] = d1 + xs * d0;
  K[2] = d2 + 2.0 * xs * d1 + xs * xs * d0;
}

}  // namespace

void strip_integrals(const Vec3& w0, const Vec3& w1, double L, Vec3& J0, Vec3& J1) {
  double K[3];
  moments_of_speed(w0, w1, L, K);
  J0 = K[0] * w0 + K[1] * w1;
  J1 = K[1] * w0 + K[2] * w1;
}

void link_drag(const Body& link, double rho, const Vec3& v_origin, const Vec3& omega, Vec3& force,
               Vec3& moment) {
  const double L = link.tip.norm();
  const Vec3 e = link.tip / L;
  // normal flow w(x) = (E₃ − ê êᵀ)(v + ω × x ê) = w0 + x w1; ω × ê is already normal to ê
  const Vec3 w0 = v_origin - e * e.dot(v_origin);
  const Vec3 w1 = omega.cross(e);
  Vec3 J0, J1;
  strip_integrals(w0, w1, L, J0, J1);
  const double k = 0.5 * rho * link.drag_coefficients[0] * link.diameter;
  force = -k * J0;
  moment = -k * e.cross(J1);
}

void box_drag(const Body& base, double rho, const Vec3& v, const Vec3& omega, Vec3& force,
              Vec3& moment) {
  const Vec3& Ls = base.box;
  const Vec3& Cd = base.drag_coefficients;
  const Vec3 area(Ls.y() * Ls.z(), Ls.x() * Ls.z(), Ls.x() * Ls.y());
  const Vec3 L2 = Ls.cwiseProduct(Ls);
  const Vec3 L4 = L2.cwiseProduct(L2);
  for (int k = 0; k < 3; ++k) {
    // translation: one projected area per axis
    force[k] = -0.5 * rho * Cd[k] * area[k] * std::abs(v[k]) * v[k];
    // rotation about k: the plates normal to the other two axes i, j sweep the water; the plate
    // normal to i spans L_j across the lever and L_k along the axis, so
    // n_k = −(ρ/2) |ω_k| ω_k L_k (C_i L_j⁴ + C_j L_i⁴) / 32
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    moment[k] =
        -0.5 * rho * std::abs(omega[k]) * omega[k] * Ls[k] * (Cd[i] * L4[j] + Cd[j] * L4[i]) / 32.0;
  }
}

}  // namespace uvms
