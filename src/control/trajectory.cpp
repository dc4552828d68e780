// Straight-line end-tip paths with a quintic or linear time law (design §7).
#include "uvms/control/trajectory.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace uvms {

TipTrajectory::TipTrajectory(std::vector<Vec3> initial_tips, const TrajectorySettings& settings)
    : start_(std::move(initial_tips)), delta_(settings.displacement), settings_(settings) {
  if (delta_.size() != start_.size()) {
    throw std::invalid_argument("TipTrajectory: " + std::to_string(start_.size()) +
                                " initial tips but " + std::to_string(delta_.size()) +
                                " displacements");
  }
  if (!(settings.duration > 0.0)) {
    throw std::invalid_argument("TipTrajectory: the duration must be > 0");
  }
}

double TipTrajectory::tau(double t) const {
  return std::clamp((t - settings_.start) / settings_.duration, 0.0, 1.0);
}

bool TipTrajectory::moving(double t) const {
  return t >= settings_.start && t < settings_.start + settings_.duration;
}

double TipTrajectory::progress(double t) const {
  const double x = tau(t);
  if (settings_.time_law == TrajectorySettings::TimeLaw::kLinear) return x;
  // s = 10τ³ − 15τ⁴ + 6τ⁵
  return x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
}

double TipTrajectory::progress_rate(double t) const {
  if (!moving(t)) return 0.0;
  const double x = tau(t);
  if (settings_.time_law == TrajectorySettings::TimeLaw::kLinear) return 1.0 / settings_.duration;
  // ds/dτ = 30τ² − 60τ³ + 30τ⁴ = 30τ²(1 − τ)²
  return 30.0 * x * x * (1.0 - x) * (1.0 - x) / settings_.duration;
}

double TipTrajectory::progress_acceleration(double t) const {
  if (!moving(t) || settings_.time_law == TrajectorySettings::TimeLaw::kLinear) return 0.0;
  const double x = tau(t);
  // d²s/dτ² = 60τ − 180τ² + 120τ³ = 60τ(1 − τ)(1 − 2τ)
  return 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (settings_.duration * settings_.duration);
}

}  // namespace uvms
