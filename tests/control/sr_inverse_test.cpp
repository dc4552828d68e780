// The singularity-robust inverse: its normal-equation path agrees with the SVD on well and badly
// conditioned, square, tall and row-weighted matrices; the damping starts below the threshold and
// keeps a singular W's solution bounded; wide matrices take the SVD.
#include "uvms/control/sr_inverse.hpp"

#include <gtest/gtest.h>

#include <random>

namespace uvms {
namespace {

// a rows × cols matrix with singular values from s_max down to s_min (log-spaced)
Eigen::MatrixXd with_singular_values(int rows, int cols, double s_max, double s_min,
                                     std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  auto random = [&](int r, int c) {
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = n(rng);
    return m;
  };
  const int k = std::min(rows, cols);
  const Eigen::MatrixXd U =
      random(rows, k).householderQr().householderQ() * Eigen::MatrixXd::Identity(rows, k);
  const Eigen::MatrixXd V =
      random(cols, k).householderQr().householderQ() * Eigen::MatrixXd::Identity(cols, k);
  Eigen::VectorXd s(k);
  for (int i = 0; i < k; ++i)
    s[i] = s_max * std::pow(s_min / s_max, k > 1 ? double(i) / (k - 1) : 0.0);
  return U * s.asDiagonal() * V.transpose();
}

Eigen::VectorXd random_vector(int n, std::mt19937& rng) {
  std::normal_distribution<double> d(0.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = d(rng);
  return v;
}

TEST(SrInverse, NormalEquationsAgreeWithTheSvd) {
  std::mt19937 rng(3);
  struct Case {
    int rows, cols;
    double s_min;  // s_max = 1
  };
  // well conditioned, the RAC's condition numbers (10³-10⁴), inside the damping band, singular
  for (const Case c : {Case{12, 12, 0.1}, Case{18, 12, 1e-3 * 0.5}, Case{18, 12, 2e-4},
                       Case{18, 12, 2e-3}, Case{24, 15, 1e-12}, Case{12, 11, 0.3}}) {
    SrInverse sr(c.rows, c.cols, 1e-3, 1e-2);
    const Eigen::MatrixXd W = with_singular_values(c.rows, c.cols, 1.0, c.s_min, rng);
    const Eigen::VectorXd b = random_vector(c.rows, rng);
    Eigen::VectorXd x_auto(c.cols), x_svd(c.cols);
    sr.solve(W, b, x_auto);
    const bool auto_used_svd = sr.used_svd();
    const double cond = sr.condition(), lam2 = sr.damping();
    sr.solve(W, b, x_svd, SrInverse::Method::kSvd);
    EXPECT_TRUE(sr.used_svd());
    EXPECT_FALSE(auto_used_svd) << c.rows << "x" << c.cols << " s_min " << c.s_min;
    EXPECT_LT((x_auto - x_svd).norm(), 1e-8 * x_svd.norm())
        << c.rows << "x" << c.cols << " s_min " << c.s_min;
    EXPECT_NEAR(lam2, sr.damping(), 1e-10 * 1e-4);
    if (c.s_min > 1e-6) EXPECT_NEAR(cond, sr.condition(), 1e-6 * sr.condition());
  }
}

TEST(SrInverse, DampingStartsBelowTheThresholdAndBoundsTheSolution) {
  std::mt19937 rng(4);
  SrInverse sr(18, 12, 1e-3, 1e-2);
  const Eigen::VectorXd b = random_vector(18, rng);
  Eigen::VectorXd x(12);
  // above the threshold: no damping, the exact least-squares solution
  const Eigen::MatrixXd W = with_singular_values(18, 12, 1.0, 2e-3, rng);
  sr.solve(W, b, x);
  EXPECT_EQ(sr.damping(), 0.0);
  const Eigen::VectorXd ls = W.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(b);
  EXPECT_LT((x - ls).norm(), 1e-8 * ls.norm());
  // a singular W: damping λ_max², and a solution no larger than ‖b‖ σ/(σ² + λ²) allows
  Eigen::MatrixXd S = W;
  S.col(11) = S.col(10);  // rank 11
  sr.solve(S, b, x);
  EXPECT_NEAR(sr.damping(), 1e-4, 1e-10);
  EXPECT_FALSE(sr.used_svd());
  EXPECT_LT(x.norm(), b.norm() / (2.0 * 1e-2));  // max of σ/(σ² + λ²) is 1/(2λ)
  EXPECT_TRUE(std::isinf(sr.condition()) || sr.condition() > 1e6);
}

TEST(SrInverse, WideMatricesTakeTheSvd) {
  std::mt19937 rng(5);
  SrInverse sr(12, 13, 1e-3, 1e-2);
  const Eigen::MatrixXd W = with_singular_values(12, 13, 1.0, 0.1, rng);
  const Eigen::VectorXd b = random_vector(12, rng);
  Eigen::VectorXd x(13);
  sr.solve(W, b, x);
  EXPECT_TRUE(sr.used_svd());
  EXPECT_EQ(sr.damping(), 0.0);  // its 12 singular values are all above the threshold
  EXPECT_LT((W * x - b).norm(), 1e-10 * b.norm());  // full row rank: an exact solution
}

}  // namespace
}  // namespace uvms
