// The χ² distribution's CDF and quantile (regularized incomplete gamma function).
#include "uvms/estimation/chi_square.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace uvms {
namespace {

constexpr int kMaxIterations = 100000;
constexpr double kEps = 1e-16;

// P(a, x) by its power series: e^{−x} x^a / Γ(a+1) Σ x^n / ((a+1)…(a+n)), for x < a + 1
double gamma_p_series(double a, double x) {
  double term = 1.0 / a, sum = term;
  for (int n = 1; n < kMaxIterations; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * kEps) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Q(a, x) = 1 − P(a, x) by its continued fraction (modified Lentz), for x ≥ a + 1
double gamma_q_fraction(double a, double x) {
  const double tiny = std::numeric_limits<double>::min() / kEps;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < kMaxIterations; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < kEps) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

}  // namespace

double chi_square_cdf(double x, double dof) {
  if (!(dof > 0.0) || !std::isfinite(dof)) {
    throw std::invalid_argument("chi_square_cdf: dof must be finite and > 0");
  }
  if (std::isnan(x)) throw std::invalid_argument("chi_square_cdf: x is NaN");
  if (x <= 0.0) return 0.0;
  if (std::isinf(x)) return 1.0;
  const double a = 0.5 * dof, h = 0.5 * x;
  return h < a + 1.0 ? gamma_p_series(a, h) : 1.0 - gamma_q_fraction(a, h);
}

double chi_square_quantile(double p, double dof) {
  if (!(dof > 0.0) || !std::isfinite(dof)) {
    throw std::invalid_argument("chi_square_quantile: dof must be finite and > 0");
  }
  if (!(p > 0.0 && p < 1.0)) {
    throw std::invalid_argument("chi_square_quantile: p must lie in (0, 1)");
  }
  // bracket, then bisect
  double lo = 0.0, hi = dof + 10.0 * std::sqrt(2.0 * dof) + 10.0;
  while (chi_square_cdf(hi, dof) < p) hi *= 2.0;
  for (int i = 0; i < 400 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chi_square_cdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace uvms
