#pragma once
/// \file
/// Physical-consistency checks shared by validate() and the model file loader (private to the
/// library). Each returns an empty optional when the value is fine, or what is wrong with it.

#include <optional>
#include <string>

#include "uvms/model/model.hpp"

namespace uvms::detail {

/// A problem found by a check: the sub-key it concerns (may be empty) and what is wrong.
struct Problem {
  std::string key;
  std::string what;
};

/// Shortest round-trip-ish text of a number for messages (up to 10 significant digits).
std::string format_number(double x);

/// Symmetric (relative tolerance 1e-9) and positive definite, or with `definite` false positive
/// semidefinite (smallest eigenvalue ≥ −1e-12 × largest magnitude).
std::optional<std::string> symmetric_problem(const Mat3& A, bool definite);

/// dead_band ≥ 0, max_voltage > dead_band, finite coefficients, forward thrust at +max_voltage
/// > 0 and reverse thrust at −max_voltage < 0, each branch strictly increasing in v over its
/// range, and the whole curve non-decreasing through the dead band (thrust just above it ≥ 0,
/// just below it ≤ 0). Problem::key is `dead_band`, `max_voltage`, `forward` or `reverse`.
std::optional<Problem> thrust_curve_problem(const ThrustCurve& curve);

}  // namespace uvms::detail
