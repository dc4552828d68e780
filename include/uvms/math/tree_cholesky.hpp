#pragma once
/// \file
/// Cholesky factorization M = Lᵀ D L (L unit lower triangular, D diagonal) of a mass matrix with
/// the sparsity of a kinematic tree (Featherstone 2005, "Efficient factorization of the
/// joint-space inertia matrix for branched kinematic trees", the LTDL form). With parent[k] the
/// parent of coordinate k (−1 at the root, parent[k] < k), M(i, j) ≠ 0 only if one of i, j is an
/// ancestor of the other, and the factor has the same pattern: no fill-in. It costs O(Σ depth²)
/// instead of O(n³/3), and needs no square roots; for the dual-arm robot the two arms never
/// couple.
///
/// A vehicle-manipulator tree has a root block: the vehicle's six coordinates form a chain at the
/// root and every other coordinate descends from the last of them. Then the 6 × 6 block is dense
/// and every other row couples to all of it, so the factorization keeps the block's Schur
/// complement and each row's coupling as fixed-size 6-vectors instead of walking ancestor lists
/// entry by entry (the same arithmetic, in another order).

#include <Eigen/Core>
#include <vector>

namespace uvms {

/// The ancestor lists of a tree of coordinates, flattened so the factorization reads them
/// without chasing parent pointers.
struct TreeSparsity {
  /// Size of the root block (the vehicle's six coordinates).
  static constexpr int kRootBlock = 6;

  TreeSparsity() = default;
  /// Throws std::invalid_argument unless −1 ≤ parent[k] < k for every k.
  explicit TreeSparsity(const std::vector<int>& parent);

  int n = 0;
  std::vector<int> parent;
  std::vector<int> start;      ///< ancestors of k are ancestors[start[k] .. start[k + 1])
  std::vector<int> ancestors;  ///< nearest first
  /// Coordinates 0 … kRootBlock − 1 form a chain from the root and every other coordinate
  /// descends from the last of them (so each of their ancestor lists ends with the whole block).
  bool root_block = false;
};

/// Factorizes the symmetric positive definite `M` in place: afterwards M(k, i), i an ancestor of
/// k, holds L(k, i) and M(k, k) holds D(k) (only those entries are read and written).
/// Returns false, leaving `M` partly overwritten, if a pivot is not positive.
bool tree_ldlt_factor(const TreeSparsity& tree, Eigen::Ref<Eigen::MatrixXd> M);

/// Solves Lᵀ D L x = b in place (x holds b on entry), with the factor from tree_ldlt_factor.
void tree_ldlt_solve(const TreeSparsity& tree, const Eigen::Ref<const Eigen::MatrixXd>& LD,
                     Eigen::Ref<Eigen::VectorXd> x);

}  // namespace uvms
