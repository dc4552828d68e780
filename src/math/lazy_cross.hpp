#pragma once
// a × b as a lazy coefficient-wise expression, for sums like v + ω × r. Internal header.
//
// Eigen returns a × b of 3-vectors as a temporary written by scalar stores; an enclosing
// vectorized sum then reads two of its entries with one packet load, which cannot be forwarded
// from the two stores and stalls for about 15 cycles (GCC 12 keeps the temporary in memory).
// Evaluated coefficient by coefficient, the sum stays in registers. Use it inside one statement
// only: the expression refers to its operands.

#include <Eigen/Core>

#include "uvms/math/types.hpp"

namespace uvms::detail {

[[gnu::always_inline]] inline auto lazy_cross(const Vec3& a, const Vec3& b) {
  return Vec3::NullaryExpr([&a, &b](Eigen::Index i) {
    const Eigen::Index j = (i + 1) % 3, k = (i + 2) % 3;
    return a[j] * b[k] - a[k] * b[j];
  });
}

}  // namespace uvms::detail
