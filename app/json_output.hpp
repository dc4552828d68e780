#pragma once
/// \file
/// Eigen vectors and matrices as nlohmann::ordered_json arrays, for the tool's JSON outputs.
/// Doubles keep full precision: nlohmann's dump() writes the shortest text that reads back to the
/// same value.

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace uvms::app {

/// A vector (or any one-column expression) as a flat JSON array.
template <typename Derived>
nlohmann::ordered_json json_vector(const Eigen::MatrixBase<Derived>& v) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

/// A matrix as a list of rows (row-major); a matrix with no columns gives rows of empty lists.
template <typename Derived>
nlohmann::ordered_json json_matrix(const Eigen::MatrixBase<Derived>& A) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (Eigen::Index r = 0; r < A.rows(); ++r) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (Eigen::Index c = 0; c < A.cols(); ++c) row.push_back(A(r, c));
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace uvms::app
