#pragma once
/// \file
/// Eigenpairs of a real symmetric matrix in storage sized once. Eigen's SelfAdjointEigenSolver
/// takes a heap workspace for its eigenvectors on every compute() of a dynamic-size matrix; this
/// one allocates nothing after construction, which the step functions need.

#include <Eigen/Core>

namespace uvms {

/// B = V diag(λ) Vᵀ of a real symmetric n × n matrix by cyclic Jacobi sweeps (Golub and Van Loan,
/// Matrix Computations, 4th ed., §8.5.3), each rotation from Eigen's JacobiRotation. compute()
/// starts from the previous call's V (from I the first time): where B has moved little since,
/// its off-diagonal part in that basis is small and one or two sweeps finish. The eigenvalues
/// come in no particular order; each column of V belongs to the same entry of eigenvalues().
class SymmetricEigen {
 public:
  static constexpr int kMaxSweeps = 30;

  explicit SymmetricEigen(int n = 0);
  /// Decomposes B (its lower triangle is read). Returns false, with the result unspecified, if B
  /// is not n × n, holds a non-finite entry, or the sweeps do not converge.
  bool compute(const Eigen::MatrixXd& B);
  /// Forget V: the next compute() starts from I.
  void reset();

  const Eigen::VectorXd& eigenvalues() const { return values_; }
  const Eigen::MatrixXd& eigenvectors() const { return V_; }
  /// Sweeps the last compute() took.
  int sweeps() const { return sweeps_; }

 private:
  Eigen::MatrixXd A_, T_, V_;
  Eigen::VectorXd values_;
  int sweeps_ = 0;
};

}  // namespace uvms
