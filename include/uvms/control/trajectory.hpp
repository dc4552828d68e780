#pragma once
/// \file
/// The desired task trajectory x_d(t) of eq. 19 (design §7): each end-tip moves on a straight line
/// from its initial position p0 to p0 + Δp, p_d(t) = p0 + s(τ) Δp with τ = clamp((t − start) /
/// duration, 0, 1) and s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (quintic: zero velocity and acceleration at both
/// ends) or s(τ) = τ (linear: constant speed); the vehicle keeps station at its initial pose.
/// Everything in Σ_I, SI units.

#include <vector>

#include "uvms/control/settings.hpp"
#include "uvms/math/types.hpp"
#include "uvms/simulation/settings.hpp"

namespace uvms {

/// Straight-line end-tip paths, one per arm (model order).
class TipTrajectory {
 public:
  /// `initial_tips`: p0 per arm, m. Throws std::invalid_argument if settings.displacement has a
  /// different number of arms or settings.duration is not positive.
  TipTrajectory(std::vector<Vec3> initial_tips, const TrajectorySettings& settings);

  int narms() const { return static_cast<int>(start_.size()); }

  /// s(τ(t)) in [0, 1]: the fraction of the path covered at t.
  double progress(double t) const;
  /// ds/dt at t, 1/s (zero before start and from start + duration on).
  double progress_rate(double t) const;
  /// d²s/dt² at t, 1/s².
  double progress_acceleration(double t) const;

  /// p_d(t) of arm `arm`, m.
  Vec3 position(int arm, double t) const { return start_[arm] + progress(t) * delta_[arm]; }
  /// ṗ_d(t), m/s.
  Vec3 velocity(int arm, double t) const { return progress_rate(t) * delta_[arm]; }
  /// p̈_d(t), m/s².
  Vec3 acceleration(int arm, double t) const { return progress_acceleration(t) * delta_[arm]; }

  /// p0 and p0 + Δp of arm `arm`, m.
  const Vec3& initial(int arm) const { return start_[arm]; }
  Vec3 target(int arm) const { return start_[arm] + delta_[arm]; }

  const TrajectorySettings& settings() const { return settings_; }

 private:
  // τ(t), and whether t lies inside the motion [start, start + duration)
  double tau(double t) const;
  bool moving(double t) const;

  std::vector<Vec3> start_;
  std::vector<Vec3> delta_;
  TrajectorySettings settings_;
};

/// The vehicle's desired pose: station keeping at its initial position and attitude (design §7).
struct StationKeeping {
  Vec3 position = Vec3::Zero();  ///< r_0d in Σ_I, m
  Vec3 rpy = Vec3::Zero();       ///< ψ_0d, rad

  /// x_0d(t) = [r_0d; ψ_0d] (constant).
  Vec6 pose(double /*t*/) const {
    Vec6 x;
    x << position, rpy;
    return x;
  }
  /// ẋ_0d(t) = 0.
  Vec6 velocity(double /*t*/) const { return Vec6::Zero(); }
};

}  // namespace uvms
