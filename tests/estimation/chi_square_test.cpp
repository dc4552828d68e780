// The χ² distribution against its closed forms (1 and 2 degrees of freedom), the normal
// approximation for many, and the quantile as the CDF's inverse.
#include "uvms/estimation/chi_square.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace uvms {
namespace {

TEST(ChiSquare, CdfMatchesTheClosedForms) {
  for (double x : {1e-4, 0.01, 0.5, 1.0, 3.0, 7.5, 20.0, 60.0}) {
    // one degree of freedom: P(Z² ≤ x) = erf(√(x/2)); two: an exponential of mean 2
    EXPECT_NEAR(chi_square_cdf(x, 1), std::erf(std::sqrt(x / 2)), 1e-13) << x;
    EXPECT_NEAR(chi_square_cdf(x, 2), -std::expm1(-x / 2), 1e-13) << x;
  }
  EXPECT_EQ(chi_square_cdf(0.0, 3), 0.0);
  EXPECT_EQ(chi_square_cdf(-1.0, 3), 0.0);
}

TEST(ChiSquare, QuantileInvertsTheCdf) {
  for (double dof : {1.0, 3.0, 6.0, 15.0, 750.0}) {
    for (double p : {0.005, 0.025, 0.5, 0.975, 0.995, 0.9999}) {
      const double x = chi_square_quantile(p, dof);
      EXPECT_NEAR(chi_square_cdf(x, dof), p, 1e-10) << dof << " " << p;
    }
  }
  // two degrees of freedom: x = −2 ln(1 − p)
  EXPECT_NEAR(chi_square_quantile(0.95, 2), -2.0 * std::log(0.05), 1e-9);
}

TEST(ChiSquare, ManyDegreesOfFreedomAreNearlyNormal) {
  // Wilson-Hilferty: (X/k)^(1/3) ~ N(1 − 2/(9k), 2/(9k)); its error falls as 1/k
  const double k = 750.0, z = 1.959963984540054;  // the normal's 97.5 % point
  const double c = 2.0 / (9.0 * k);
  const double wh = k * std::pow(1.0 - c + z * std::sqrt(c), 3.0);
  EXPECT_NEAR(chi_square_quantile(0.975, k), wh, 1e-3 * wh);
}

TEST(ChiSquare, RejectsBadArguments) {
  EXPECT_THROW(chi_square_cdf(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(chi_square_cdf(std::nan(""), 2.0), std::invalid_argument);
  EXPECT_THROW(chi_square_quantile(1.0, 2.0), std::invalid_argument);
  EXPECT_THROW(chi_square_quantile(0.0, 2.0), std::invalid_argument);
}

}  // namespace
}  // namespace uvms
