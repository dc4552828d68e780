#pragma once
/// \file
/// The plant state q, ζ (eq. 13, 15): base position r_0, base attitude as a unit quaternion
/// (^I R_0; roll-pitch-yaw ψ_0 only at the interfaces), joint angles φ and generalized velocity
/// ζ = [ṙ_0; ω_0; φ̇] with ṙ_0 and ω_0 in Σ_I (design §1).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "uvms/model/model.hpp"

namespace uvms {

struct State {
  Vec3 r0 = Vec3::Zero();                                  ///< base CoM in Σ_I, m
  Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();  ///< ^I R_0 as a unit quaternion
  Eigen::VectorXd phi;   ///< joint angles, rad (arms in model order)
  Eigen::VectorXd zeta;  ///< [ṙ_0; ω_0; φ̇] (6 + njoints), Σ_I, m/s and rad/s

  State() = default;
  /// Zero state (base at the origin, level, at rest, zero joint angles) sized for the model.
  explicit State(const Model& model);

  /// Base twist ν_0 = [ṙ_0; ω_0].
  auto nu0() { return zeta.head<6>(); }
  auto nu0() const { return zeta.head<6>(); }
  /// Joint velocities φ̇.
  auto phi_dot() { return zeta.tail(zeta.size() - 6); }
  auto phi_dot() const { return zeta.tail(zeta.size() - 6); }
};

}  // namespace uvms
