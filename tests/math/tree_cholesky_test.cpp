// Tree-sparse LᵀDL against Eigen's dense Cholesky, on random trees.
#include "uvms/math/tree_cholesky.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

namespace uvms {
namespace {

// a random SPD matrix with the sparsity of the tree: M = Σ over coordinates k of a random
// positive "subtree inertia" coupling k with its ancestors only (as a mass matrix does)
Eigen::MatrixXd random_tree_matrix(const std::vector<int>& parent, std::mt19937& rng) {
  const int n = static_cast<int>(parent.size());
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k) {
    // v: nonzero on k and its ancestors; M += v vᵀ keeps the pattern
    Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
    for (int i = k; i >= 0; i = parent[i]) v[i] = U(rng);
    M += v * v.transpose();
    M(k, k) += 0.1;
  }
  return M;
}

std::vector<int> random_tree(int n, std::mt19937& rng) {
  std::vector<int> parent(n, -1);
  for (int k = 1; k < n; ++k) parent[k] = std::uniform_int_distribution<int>(-1, k - 1)(rng);
  return parent;
}

// factorizes M by the tree's LᵀDL and checks it against Eigen's dense Cholesky: the solution for
// a random right-hand side, Lᵀ D L = M with no fill-in, and every entry outside the pattern left
// untouched
void expect_factor_matches_dense(const std::vector<int>& parent, const Eigen::MatrixXd& M,
                                 std::mt19937& rng) {
  const int n = static_cast<int>(parent.size());
  const TreeSparsity tree(parent);
  Eigen::MatrixXd LD = M;
  ASSERT_TRUE(tree_ldlt_factor(tree, LD));
  Eigen::VectorXd b(n);
  for (int k = 0; k < n; ++k) b[k] = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
  Eigen::VectorXd x = b;
  tree_ldlt_solve(tree, LD, x);
  const Eigen::VectorXd x_dense = M.llt().solve(b);
  EXPECT_LT((x - x_dense).norm(), 1e-10 * x_dense.norm()) << "n = " << n;
  Eigen::MatrixXd L = Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd d(n);
  for (int k = 0; k < n; ++k) {
    d[k] = LD(k, k);
    for (int i = parent[k]; i >= 0; i = parent[i]) L(k, i) = LD(k, i);
  }
  EXPECT_LT((L.transpose() * d.asDiagonal() * L - M).norm(), 1e-12 * M.norm()) << "n = " << n;
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      bool ancestor = i == k;
      for (int a = parent[k]; a >= 0; a = parent[a]) ancestor = ancestor || a == i;
      if (!ancestor) EXPECT_EQ(LD(k, i), M(k, i)) << "entry " << k << ", " << i;
    }
  }
}

TEST(TreeLdlt, SolvesLikeDenseCholeskyOnRandomTrees) {
  std::mt19937 rng(40);
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<int> parent = random_tree(1 + trial % 20, rng);
    expect_factor_matches_dense(parent, random_tree_matrix(parent, rng), rng);
  }
}

// a vehicle-manipulator tree: coordinates 0 … 5 a chain, the rest hanging from 5 in random
// chains and branches (the factorization's root-block path)
std::vector<int> random_vehicle_tree(int n, std::mt19937& rng) {
  std::vector<int> parent(n);
  for (int k = 0; k < 6; ++k) parent[k] = k - 1;
  for (int k = 6; k < n; ++k) parent[k] = std::uniform_int_distribution<int>(5, k - 1)(rng);
  return parent;
}

TEST(TreeLdlt, SolvesLikeDenseCholeskyOnVehicleTrees) {
  std::mt19937 rng(41);
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<int> parent = random_vehicle_tree(6 + trial % 16, rng);
    ASSERT_TRUE(TreeSparsity(parent).root_block);
    expect_factor_matches_dense(parent, random_tree_matrix(parent, rng), rng);
  }
}

TEST(TreeLdlt, FindsTheRootBlockOnlyWhereEveryOuterCoordinateHangsFromIt) {
  EXPECT_TRUE(TreeSparsity({-1, 0, 1, 2, 3, 4}).root_block);
  EXPECT_TRUE(TreeSparsity({-1, 0, 1, 2, 3, 4, 5, 6, 5}).root_block);
  EXPECT_FALSE(TreeSparsity({-1, 0, 1, 2, 3, 4, 3}).root_block);  // hangs from 3
  EXPECT_FALSE(TreeSparsity({-1, 0, 1, 2, 3, 3, 5}).root_block);  // 0 … 5 not a chain
  EXPECT_FALSE(TreeSparsity({-1, 0, 1, 2, 3}).root_block);        // too small
}

TEST(TreeLdlt, RejectsIndefiniteMatricesAndBadTrees) {
  const TreeSparsity chain({-1, 0});
  Eigen::MatrixXd M(2, 2);
  M << 1.0, 2.0, 2.0, 1.0;  // eigenvalues 3 and −1
  EXPECT_FALSE(tree_ldlt_factor(chain, M));
  EXPECT_THROW(TreeSparsity({0}), std::invalid_argument);
  EXPECT_THROW(TreeSparsity({-1, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace uvms
