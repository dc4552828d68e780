// Tree-sparse Cholesky M = Lᵀ D L (Featherstone 2005), no fill-in.
#include "uvms/math/tree_cholesky.hpp"

#include <cassert>
#include <cmath>
#include <stdexcept>

namespace uvms {
namespace {

constexpr int kR = TreeSparsity::kRootBlock;
using RootVec = Eigen::Matrix<double, kR, 1>;
using RootMat = Eigen::Matrix<double, kR, kR>;

// any tree: eliminate k, then update the block of its ancestors with the still unscaled row k
// (the ancestors of an ancestor a[p] of k are a[p + 1], a[p + 2], …)
bool factor_any_tree(const TreeSparsity& tree, Eigen::Ref<Eigen::MatrixXd> M) {
  const int* anc = tree.ancestors.data();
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

// with a root block: the same elimination, leaves first, but each row's coupling to the block is
// handled as one fixed-size 6-vector, and the block itself as a dense 6 × 6 Schur complement S
// in registers, factorized at the end with fully unrolled loops
bool factor_with_root_block(const TreeSparsity& tree, Eigen::Ref<Eigen::MatrixXd> M) {
  const int* anc = tree.ancestors.data();
  const int n = tree.n;
  RootMat S = M.topLeftCorner<kR, kR>().selfadjointView<Eigen::Lower>();

  for (int k = n - 1; k >= kR; --k) {
    const double d = M(k, k);
    if (!(d > 0.0)) return false;
    const double inv = 1.0 / d;
    const RootVec c = M.row(k).head<kR>().transpose();
    // outer ancestors of k: the list up to the root block
    const int b = tree.start[k], e = tree.start[k + 1] - kR;
    for (int p = b; p < e; ++p) {
      const int i = anc[p];
      const double lki = M(k, i) * inv;
      for (int q = p; q < e; ++q) M(i, anc[q]) -= lki * M(k, anc[q]);
      M.row(i).head<kR>() -= lki * c.transpose();
      M(k, i) = lki;
    }
    // the block's Schur complement, and row k's coupling scaled into L
    const RootVec l = inv * c;
    S.noalias() -= l * c.transpose();
    M.row(k).head<kR>() = l.transpose();
  }

  // the root block is a chain: dense LᵀDL of S, leaves first (only its lower triangle is read)
#pragma GCC unroll 6
  for (int k = kR - 1; k >= 0; --k) {
    const double d = S(k, k);
    if (!(d > 0.0)) return false;
    const double inv = 1.0 / d;
#pragma GCC unroll 6
    for (int i = k - 1; i >= 0; --i) {
      const double lki = S(k, i) * inv;
#pragma GCC unroll 6
      for (int j = i; j >= 0; --j) S(i, j) -= lki * S(k, j);
      S(k, i) = lki;
    }
  }
  M.topLeftCorner<kR, kR>().triangularView<Eigen::Lower>() = S;
  return true;
}

}  // namespace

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
  // a root block: 0 … 5 a chain, and every later ancestor list ends with 5, 4, …, 0
  root_block = n >= kR;
  for (int k = 0; k < n && root_block; ++k) {
    if (k < kR) {
      root_block = parent[k] == k - 1;
    } else {
      const int e = start[k + 1];
      root_block = e - start[k] >= kR && ancestors[e - kR] == kR - 1;
    }
  }
}

bool tree_ldlt_factor(const TreeSparsity& tree, Eigen::Ref<Eigen::MatrixXd> M) {
  assert(M.rows() == tree.n && M.cols() == tree.n);
  return tree.root_block ? factor_with_root_block(tree, M) : factor_any_tree(tree, M);
}

void tree_ldlt_solve(const TreeSparsity& tree, const Eigen::Ref<const Eigen::MatrixXd>& LD,
                     Eigen::Ref<Eigen::VectorXd> x) {
  const int* anc = tree.ancestors.data();
  if (!tree.root_block) {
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
    return;
  }
  // with a root block: the block's part of x stays in a register-sized vector
  RootVec x0 = x.head<kR>();
  // Lᵀ y = b, leaves first: the outer coordinates, then the block (loops unrolled)
  for (int k = tree.n - 1; k >= kR; --k) {
    const double xk = x[k];
    for (int p = tree.start[k]; p < tree.start[k + 1] - kR; ++p) x[anc[p]] -= LD(k, anc[p]) * xk;
    x0 -= xk * LD.row(k).head<kR>().transpose();
  }
#pragma GCC unroll 6
  for (int k = kR - 1; k >= 1; --k) {
#pragma GCC unroll 6
    for (int i = 0; i < k; ++i) x0[i] -= LD(k, i) * x0[k];
  }
  // z = D⁻¹ y, then L x = z, root first: the block, then the outer coordinates
  x0.array() /= LD.diagonal().head<kR>().array();
  for (int k = kR; k < tree.n; ++k) x[k] /= LD(k, k);
#pragma GCC unroll 6
  for (int k = 1; k < kR; ++k) {
#pragma GCC unroll 6
    for (int i = 0; i < k; ++i) x0[k] -= LD(k, i) * x0[i];
  }
  for (int k = kR; k < tree.n; ++k) {
    double sum = x[k] - LD.row(k).head<kR>().dot(x0);
    for (int p = tree.start[k]; p < tree.start[k + 1] - kR; ++p) sum -= LD(k, anc[p]) * x[anc[p]];
    x[k] = sum;
  }
  x.head<kR>() = x0;
}

}  // namespace uvms
