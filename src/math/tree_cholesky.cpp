// Tree-sparse Cholesky M = Lᵀ D L (Featherstone 2005), no fill-in.
#include "uvms/math/tree_cholesky.hpp"

#include <cassert>
#include <cmath>
#include <stdexcept>

namespace uvms {

TreeSparsity::TreeSparsity(const std::vector<int>& parent_in)
    : n(static_cast<int>(parent_in.size())), parent(parent_in), start(n + 1, 0) {
  for (int k = 0; k < n; ++k) {
    if (parent[k] < -1 || parent[k] >= k) {
      throw std::invalid_argument("TreeSparsity: parent[k] must lie in [-1, k)");
    }
    start[k] = static_cast<int>(ancestors.size());
    for (int i = parent[k]; i >= 0; i = parent[i]) ancestors.push_back(i);
  }
  start[n] = static_cast<int>(ancestors.size());
}

bool tree_ldlt_factor(const TreeSparsity& tree, Eigen::Ref<Eigen::MatrixXd> M) {
  assert(M.rows() == tree.n && M.cols() == tree.n);
  const int* anc = tree.ancestors.data();
  // leaves first: eliminate k, then update the block of its ancestors with the still unscaled
  // row k (the ancestors of an ancestor a[p] of k are a[p + 1], a[p + 2], …)
  for (int k = tree.n - 1; k >= 0; --k) {
    const double d = M(k, k);
    if (!(d > 0.0)) return false;
    const double inv = 1.0 / d;
    const int b = tree.start[k], e = tree.start[k + 1];
    for (int p = b; p < e; ++p) {
      const int i = anc[p];
      const double lki = M(k, i) * inv;
      for (int q = p; q < e; ++q) M(i, anc[q]) -= lki * M(k, anc[q]);
      M(k, i) = lki;
    }
  }
  return true;
}

void tree_ldlt_solve(const TreeSparsity& tree, const Eigen::Ref<const Eigen::MatrixXd>& LD,
                     Eigen::Ref<Eigen::VectorXd> x) {
  const int* anc = tree.ancestors.data();
  // Lᵀ y = b, leaves first
  for (int k = tree.n - 1; k >= 0; --k) {
    const double xk = x[k];
    for (int p = tree.start[k]; p < tree.start[k + 1]; ++p) x[anc[p]] -= LD(k, anc[p]) * xk;
  }
  // z = D⁻¹ y: independent divisions
  for (int k = 0; k < tree.n; ++k) x[k] /= LD(k, k);
  // L x = z, root first
  for (int k = 0; k < tree.n; ++k) {
    double sum = x[k];
    for (int p = tree.start[k]; p < tree.start[k + 1]; ++p) sum -= LD(k, anc[p]) * x[anc[p]];
    x[k] = sum;
  }
}

}  // namespace uvms
