// Tree-sparse Cholesky M = Lᵀ L (Featherstone 2005), no fill-in.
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

bool tree_cholesky_factor(const TreeSparsity& tree, Eigen::Ref<Eigen::MatrixXd> M) {
  assert(M.rows() == tree.n && M.cols() == tree.n);
  const int* anc = tree.ancestors.data();
  // leaves first: eliminate k, then update the block of its ancestors (the ancestors of an
  // ancestor a[p] of k are a[p + 1], a[p + 2], …)
  for (int k = tree.n - 1; k >= 0; --k) {
    if (!(M(k, k) > 0.0)) return false;
    const double d = std::sqrt(M(k, k));
    M(k, k) = d;
    const int b = tree.start[k], e = tree.start[k + 1];
    const double inv = 1.0 / d;
    for (int p = b; p < e; ++p) M(k, anc[p]) *= inv;
    for (int p = b; p < e; ++p) {
      const int i = anc[p];
      const double lki = M(k, i);
      M(i, i) -= lki * lki;
      for (int q = p + 1; q < e; ++q) M(i, anc[q]) -= lki * M(k, anc[q]);
    }
  }
  return true;
}

void tree_cholesky_solve(const TreeSparsity& tree, const Eigen::Ref<const Eigen::MatrixXd>& L,
                         Eigen::Ref<Eigen::VectorXd> x) {
  const int* anc = tree.ancestors.data();
  // Lᵀ y = b, leaves first
  for (int k = tree.n - 1; k >= 0; --k) {
    x[k] /= L(k, k);
    for (int p = tree.start[k]; p < tree.start[k + 1]; ++p) x[anc[p]] -= L(k, anc[p]) * x[k];
  }
  // L x = y, root first
  for (int k = 0; k < tree.n; ++k) {
    double sum = x[k];
    for (int p = tree.start[k]; p < tree.start[k + 1]; ++p) sum -= L(k, anc[p]) * x[anc[p]];
    x[k] = sum / L(k, k);
  }
}

}  // namespace uvms
