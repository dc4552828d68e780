#pragma once
/// \file
/// The singularity-robust least-squares inverse of the RAC (paper eq. 18's W⁺, design §4):
/// for W (m × n) with singular values σ_i and a damping λ² that grows from 0 as the smallest
/// singular value σ_min falls below a threshold ε,
///
///   λ² = λ_max² (1 − (σ_min/ε)²) for σ_min < ε, else 0,
///   x = W⁺ b = V diag(σ_i / (σ_i² + λ²)) Uᵀ b = (WᵀW + λ² E)⁻¹ Wᵀ b.
///
/// σ_min is the smallest of the min(m, n) singular values. The second form costs a fraction of
/// the SVD: the eigenvalues of WᵀW give σ_i², and a Cholesky factorization the solve. It squares
/// W's condition number, so it is used only where that costs nothing that matters: m ≥ n and the
/// damped WᵀW's condition number (σ_max² / (σ_min² + λ²)) at most 10⁸, which keeps its relative
/// error below about 10⁻⁸. Otherwise, and when asked, the SVD (Eigen::JacobiSVD) does it.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace uvms {

class SrInverse {
 public:
  enum class Method {
    kAuto,  ///< the normal equations when accurate enough (above), else the SVD
    kSvd,   ///< always the SVD
  };

  /// For W of `rows` × `cols`, threshold ε ≥ 0 and damping λ_max ≥ 0. Sizes its workspaces.
  SrInverse(int rows, int cols, double threshold, double damping);

  /// x = W⁺ b (W rows × cols, b rows, x cols). Allocates nothing.
  void solve(const Eigen::MatrixXd& W, const Eigen::VectorXd& b, Eigen::VectorXd& x,
             Method method = Method::kAuto);

  /// σ_max / σ_min of the last W (infinite for a zero σ_min).
  double condition() const { return condition_; }
  /// λ² of the last solve.
  double damping() const { return lambda2_; }
  /// Whether the last solve was damped (λ² > 0: σ_min below the threshold).
  bool damped() const { return lambda2_ > 0.0; }
  /// Whether the last solve used the SVD.
  bool used_svd() const { return used_svd_; }

 private:
  double lambda2(double s_min) const;

  int rows_, cols_;
  double threshold_, damping_;
  Eigen::MatrixXd G_;  // WᵀW, then damped
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  Eigen::VectorXd work_;
  double condition_ = 0.0, lambda2_ = 0.0;
  bool used_svd_ = false;
};

}  // namespace uvms
