// The vectorized sines and cosines against std::sin and std::cos.
#include "uvms/math/sincos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace uvms {
namespace {

// relative error within two machine epsilons (about one ulp), near the zeros of sin and cos too
TEST(SinCos, MatchesTheStandardLibrary) {
  std::mt19937 rng(50);
  double worst_s = 0.0, worst_c = 0.0;
  for (double scale : {1e-8, 1.0, 4.0, 100.0, 9e5}) {
    std::uniform_real_distribution<double> U(-scale, scale);
    for (int n = 0; n < 20000; ++n) {
      const Eigen::Array4d x(U(rng), U(rng), U(rng), U(rng));
      Eigen::Array4d s, c;
      sin_cos(x, s, c);
      for (int i = 0; i < 4; ++i) {
        const double ref_s = std::sin(x[i]), ref_c = std::cos(x[i]);
        worst_s = std::max(worst_s, std::abs(s[i] - ref_s) / std::abs(ref_s));
        worst_c = std::max(worst_c, std::abs(c[i] - ref_c) / std::abs(ref_c));
      }
    }
  }
  const double eps = std::numeric_limits<double>::epsilon();
  EXPECT_LT(worst_s, 2.0 * eps);
  EXPECT_LT(worst_c, 2.0 * eps);
}

TEST(SinCos, ExactAtZeroAndFallsBackOutsideTheReductionRange) {
  Eigen::Array4d s, c;
  sin_cos(Eigen::Array4d(0.0, -0.0, 1e7, -3e9), s, c);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_EQ(c[1], 1.0);
  EXPECT_EQ(s[2], std::sin(1e7));
  EXPECT_EQ(c[3], std::cos(-3e9));
  sin_cos(Eigen::Array4d(std::numeric_limits<double>::quiet_NaN(), 1.0, 2.0, 3.0), s, c);
  EXPECT_TRUE(std::isnan(s[0]) && std::isnan(c[0]));
  EXPECT_EQ(s[1], std::sin(1.0));
}

}  // namespace
}  // namespace uvms
