// The singularity-robust least-squares inverse: normal equations where accurate, else the SVD.
#include "uvms/control/sr_inverse.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace uvms {
namespace {

// the largest condition number of the damped WᵀW at which the normal equations are used
constexpr double kMaxGramCondition = 1e8;

double ratio(double s_max, double s_min) {
  return s_min > 0.0 ? s_max / s_min : std::numeric_limits<double>::infinity();
}

}  // namespace

SrInverse::SrInverse(int rows, int cols, double threshold, double damping)
    : rows_(rows),
      cols_(cols),
      threshold_(threshold),
      damping_(damping),
      G_(Eigen::MatrixXd::Zero(cols, cols)),
      eigen_(cols),
      llt_(cols),
      svd_(rows, cols, Eigen::ComputeThinU | Eigen::ComputeThinV),
      work_(Eigen::VectorXd::Zero(std::min(rows, cols))) {}

double SrInverse::lambda2(double s_min) const {
  if (s_min >= threshold_) return 0.0;
  const double r = s_min / threshold_;
  return damping_ * damping_ * (1.0 - r * r);
}

void SrInverse::solve(const Eigen::MatrixXd& W, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                      Method method) {
  assert(W.rows() == rows_ && W.cols() == cols_ && b.size() == rows_ && x.size() == cols_);
  if (method == Method::kAuto && rows_ >= cols_) {
    G_.noalias() = W.transpose() * W;
    eigen_.compute(G_, Eigen::EigenvaluesOnly);
    const auto& sigma2 = eigen_.eigenvalues();  // ascending
    const double s_max = std::sqrt(std::max(sigma2[cols_ - 1], 0.0));
    const double s_min = std::sqrt(std::max(sigma2[0], 0.0));
    const double lam2 = lambda2(s_min);
    if (eigen_.info() == Eigen::Success &&
        kMaxGramCondition * (s_min * s_min + lam2) >= s_max * s_max) {
      G_.diagonal().array() += lam2;
      llt_.compute(G_);
      if (llt_.info() == Eigen::Success) {
        x.noalias() = W.transpose() * b;
        llt_.solveInPlace(x);
        condition_ = ratio(s_max, s_min);
        lambda2_ = lam2;
        used_svd_ = false;
        return;
      }
    }
  }
  svd_.compute(W);
  const auto& sigma = svd_.singularValues();  // descending
  const double s_max = sigma[0], s_min = sigma[sigma.size() - 1];
  const double lam2 = lambda2(s_min);
  work_.noalias() = svd_.matrixU().transpose() * b;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) {
    const double s = sigma[i];
    work_[i] = (s * s + lam2) > 0.0 ? work_[i] * s / (s * s + lam2) : 0.0;
  }
  x.noalias() = svd_.matrixV() * work_;
  condition_ = ratio(s_max, s_min);
  lambda2_ = lam2;
  used_svd_ = true;
}

}  // namespace uvms
