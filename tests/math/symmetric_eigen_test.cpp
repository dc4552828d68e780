// The warm-started Jacobi eigen-decomposition against Eigen's tridiagonal QR (an independent
// algorithm), on random symmetric matrices.
#include "uvms/math/symmetric_eigen.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <limits>
#include <random>
#include <vector>

namespace uvms {
namespace {

Eigen::MatrixXd random_symmetric(int n, std::mt19937& rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) A(i, j) = N(rng);
  }
  return 0.5 * (A + A.transpose());
}

std::vector<double> sorted(const Eigen::VectorXd& v) {
  std::vector<double> s(v.data(), v.data() + v.size());
  std::sort(s.begin(), s.end());
  return s;
}

// B V = V Λ, Vᵀ V = I and the eigenvalues of Eigen's solver, each to a few ε ‖B‖
void expect_decomposes(const SymmetricEigen& e, const Eigen::MatrixXd& B) {
  const int n = static_cast<int>(B.rows());
  const double scale = B.norm() * n * std::numeric_limits<double>::epsilon();
  const Eigen::MatrixXd& V = e.eigenvectors();
  EXPECT_LE((B * V - V * e.eigenvalues().asDiagonal()).norm(), 10.0 * scale);
  EXPECT_LE((V.transpose() * V - Eigen::MatrixXd::Identity(n, n)).norm(),
            10.0 * n * std::numeric_limits<double>::epsilon());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> reference(B, Eigen::EigenvaluesOnly);
  const std::vector<double> ours = sorted(e.eigenvalues());
  for (int k = 0; k < n; ++k) EXPECT_NEAR(ours[k], reference.eigenvalues()[k], 10.0 * scale);
}

TEST(SymmetricEigen, DecomposesRandomSymmetricMatrices) {
  std::mt19937 rng(11);
  for (const int n : {1, 2, 3, 6, 9, 17, 42}) {
    for (int trial = 0; trial < 5; ++trial) {
      SCOPED_TRACE(testing::Message() << "n = " << n << ", trial " << trial);
      const Eigen::MatrixXd B = random_symmetric(n, rng);
      SymmetricEigen e(n);
      ASSERT_TRUE(e.compute(B));
      expect_decomposes(e, B);
    }
  }
}

TEST(SymmetricEigen, ReadsTheLowerTriangleOnly) {
  std::mt19937 rng(12);
  const Eigen::MatrixXd B = random_symmetric(6, rng);
  Eigen::MatrixXd lower = B;
  lower.triangularView<Eigen::StrictlyUpper>().setConstant(1e3);
  SymmetricEigen e(6);
  ASSERT_TRUE(e.compute(lower));
  expect_decomposes(e, B);
}

TEST(SymmetricEigen, RepeatedAndZeroEigenvalues) {
  // a rank-2 matrix with a double eigenvalue: Q diag(3, 3, 0, 0, 0) Qᵀ
  std::mt19937 rng(13);
  const Eigen::MatrixXd Q =
      Eigen::HouseholderQR<Eigen::MatrixXd>(random_symmetric(5, rng)).householderQ() *
      Eigen::MatrixXd::Identity(5, 5);
  Eigen::VectorXd d(5);
  d << 3.0, 3.0, 0.0, 0.0, 0.0;
  const Eigen::MatrixXd B = Q * d.asDiagonal() * Q.transpose();
  SymmetricEigen e(5);
  ASSERT_TRUE(e.compute(B));
  expect_decomposes(e, B);
}

// the use it serves: a matrix that moves a little between calls; starting from the last
// eigenvectors takes fewer sweeps than starting from I, and gives the same decomposition
TEST(SymmetricEigen, AWarmStartTakesFewerSweepsAndAgrees) {
  std::mt19937 rng(14);
  const int n = 6;
  const Eigen::MatrixXd B = random_symmetric(n, rng);
  const Eigen::MatrixXd dB = 1e-3 * random_symmetric(n, rng);
  SymmetricEigen warm(n);
  ASSERT_TRUE(warm.compute(B));
  ASSERT_TRUE(warm.compute(B + dB));
  SymmetricEigen cold(n);
  ASSERT_TRUE(cold.compute(B + dB));
  EXPECT_LT(warm.sweeps(), cold.sweeps());
  expect_decomposes(warm, B + dB);
  EXPECT_NEAR(sorted(warm.eigenvalues())[0], sorted(cold.eigenvalues())[0], 1e-13);
  // reset() forgets the basis: the next call sweeps as a first one does
  warm.reset();
  ASSERT_TRUE(warm.compute(B + dB));
  EXPECT_EQ(warm.sweeps(), cold.sweeps());
}

TEST(SymmetricEigen, RefusesBadInput) {
  SymmetricEigen e(3);
  EXPECT_FALSE(e.compute(Eigen::MatrixXd::Identity(4, 4)));
  Eigen::MatrixXd B = Eigen::MatrixXd::Identity(3, 3);
  B(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(e.compute(B));
  // and recovers from it
  EXPECT_TRUE(e.compute(Eigen::MatrixXd::Identity(3, 3)));
}

}  // namespace
}  // namespace uvms
