// Roll-pitch-yaw convention and eq. 14's S_ψ (design §1).
#include "uvms/math/rotation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "test_util.hpp"

namespace uvms {
namespace {

TEST(Rotation, RpyMatrixIsRzRyRx) {
  const Vec3 rpy(0.3, -0.7, 2.1);
  const Mat3 expected =
      (Eigen::AngleAxisd(rpy[2], Vec3::UnitZ()) * Eigen::AngleAxisd(rpy[1], Vec3::UnitY()) *
       Eigen::AngleAxisd(rpy[0], Vec3::UnitX()))
          .toRotationMatrix();
  EXPECT_LT((rpy_to_matrix(rpy) - expected).norm(), 1e-14);
}

TEST(Rotation, RpyRoundTrip) {
  std::mt19937 rng(1);
  for (int n = 0; n < 200; ++n) {
    const Vec3 rpy(test::uniform(rng, -3.1, 3.1), test::uniform(rng, -1.5, 1.5),
                   test::uniform(rng, -3.1, 3.1));
    EXPECT_LT((matrix_to_rpy(rpy_to_matrix(rpy)) - rpy).norm(), 1e-12);
  }
}

TEST(Rotation, GimbalLockStillReproducesTheMatrix) {
  const Mat3 R = rpy_to_matrix(Vec3(0.4, M_PI / 2, 0.0));
  EXPECT_LT((rpy_to_matrix(matrix_to_rpy(R)) - R).norm(), 1e-12);
}

// ω̃ = Ṙ Rᵀ along ψ(t); S_ψ must map ψ̇ to that ω (the paper's printed S_ψ fails this)
TEST(Rotation, SPsiMapsRpyRatesToAngularVelocity) {
  std::mt19937 rng(2);
  for (int n = 0; n < 100; ++n) {
    const Vec3 psi(test::uniform(rng, -3, 3), test::uniform(rng, -1.4, 1.4),
                   test::uniform(rng, -3, 3));
    const Vec3 psi_dot = test::random_vec3(rng, 1.0);
    const double dt = 1e-6;
    const Mat3 R_dot =
        (rpy_to_matrix(psi + dt * psi_dot) - rpy_to_matrix(psi - dt * psi_dot)) / (2 * dt);
    const Mat3 W = R_dot * rpy_to_matrix(psi).transpose();
    const Vec3 omega(W(2, 1), W(0, 2), W(1, 0));
    EXPECT_LT((S_psi(psi) * psi_dot - omega).norm(), 1e-8);
  }
}

TEST(Rotation, SkewIsCrossProduct) {
  const Vec3 a(1, -2, 3), b(0.5, 4, -1);
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
}

TEST(Rotation, WrapAngle) {
  EXPECT_DOUBLE_EQ(wrap_angle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrap_angle(-M_PI), M_PI);
  EXPECT_NEAR(wrap_angle(3 * M_PI / 2), -M_PI / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2 * M_PI, 1e-15);
}

}  // namespace
}  // namespace uvms
