#pragma once
/// \file
/// The χ² distribution, for innovation gates and consistency tests of estimators: its cumulative
/// distribution function through the regularized lower incomplete gamma function
/// P(k/2, x/2) (series below a + 1, Lentz's continued fraction for Q = 1 − P above), and its
/// quantile by bisection on the CDF.

namespace uvms {

/// P(X ≤ x) for X ~ χ²(dof). Throws std::invalid_argument for dof ≤ 0 or a NaN x (x ≤ 0
/// gives 0).
double chi_square_cdf(double x, double dof);

/// The x with chi_square_cdf(x, dof) = p, to a relative 1e-12. Throws std::invalid_argument for
/// dof ≤ 0 or p outside (0, 1).
double chi_square_quantile(double p, double dof);

}  // namespace uvms
