// Cyclic Jacobi eigen-decomposition, warm-started (include/uvms/math/symmetric_eigen.hpp).
#include "uvms/math/symmetric_eigen.hpp"

#include <Eigen/Jacobi>
#include <cmath>
#include <limits>

namespace uvms {

SymmetricEigen::SymmetricEigen(int n)
    : A_(Eigen::MatrixXd::Zero(n, n)),
      T_(Eigen::MatrixXd::Zero(n, n)),
      V_(Eigen::MatrixXd::Identity(n, n)),
      values_(Eigen::VectorXd::Zero(n)) {}

void SymmetricEigen::reset() { V_.setIdentity(); }

bool SymmetricEigen::compute(const Eigen::MatrixXd& B) {
  const Eigen::Index n = A_.rows();
  sweeps_ = 0;
  if (B.rows() != n || B.cols() != n) return false;
  // A = Vᵀ B V from the lower triangle
  A_.triangularView<Eigen::StrictlyUpper>() = B.transpose().triangularView<Eigen::StrictlyUpper>();
  A_.triangularView<Eigen::Lower>() = B.triangularView<Eigen::Lower>();
  if (!A_.allFinite()) return false;
  T_.noalias() = A_ * V_;
  A_.noalias() = V_.transpose() * T_;
  // a sweep rotates away every off-diagonal pair; done when what is left is below rounding of the
  // diagonal (the eigenvalues then carry errors of order ε ‖B‖)
  const double tolerance = std::numeric_limits<double>::epsilon() * A_.norm();
  for (; sweeps_ < kMaxSweeps; ++sweeps_) {
    double off = 0.0;
    for (Eigen::Index q = 1; q < n; ++q) off += A_.col(q).head(q).squaredNorm();
    if (std::sqrt(2.0 * off) <= tolerance) break;
    for (Eigen::Index p = 0; p + 1 < n; ++p) {
      for (Eigen::Index q = p + 1; q < n; ++q) {
        Eigen::JacobiRotation<double> J;
        if (!J.makeJacobi(A_, p, q)) continue;  // A(p, q) is already zero
        A_.applyOnTheLeft(p, q, J.adjoint());
        A_.applyOnTheRight(p, q, J);
        A_(p, q) = A_(q, p) = 0.0;
        V_.applyOnTheRight(p, q, J);
      }
    }
  }
  values_ = A_.diagonal();
  if (sweeps_ == kMaxSweeps) {
    V_.setIdentity();
    return false;
  }
  return true;
}

}  // namespace uvms
