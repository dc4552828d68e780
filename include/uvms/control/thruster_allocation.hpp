#pragma once
/// \file
/// From a vehicle wrench to thruster voltages (design §4): the body-frame wrench is split over the
/// thrusters by the (pseudo)inverse of the thruster matrix, each thrust is clamped to its
/// asymmetric range, then turned into a voltage by the inverse thrust curve (inverse_thrust.hpp)
/// with the controller's dead-band rounding.

#include <Eigen/Core>

#include "uvms/control/controller.hpp"
#include "uvms/control/settings.hpp"
#include "uvms/model/model.hpp"

namespace uvms {

class ThrusterAllocation {
 public:
  /// Precomputes the pseudo-inverse of the thruster matrix (minimum-norm thrusts; exact inverse
  /// for six independent thrusters as on the paper's robot). Throws std::invalid_argument if the
  /// model has no thrusters (scenarios refuse such a model with an InputError first).
  ThrusterAllocation(const Model& model, ControllerSettings::DeadBand dead_band);

  /// Writes cmd.thrusts, cmd.voltages and cmd.thruster_saturated for the wrench u_0 = [f_0; τ_0]
  /// in Σ_I (τ_0 about the vehicle CoM) at vehicle attitude R_I0. No allocation. Throws
  /// std::invalid_argument if cmd.voltages or cmd.thruster_saturated has not nthrusters entries.
  void allocate(const Vec6& u0, const Mat3& R_I0, ControlCommand& cmd) const;

  /// The wrench [f_0; τ_0] in Σ_I that thrusts F produce at attitude R_I0. Throws
  /// std::invalid_argument if thrusts has not nthrusters entries.
  Vec6 wrench(const Eigen::VectorXd& thrusts, const Mat3& R_I0) const;

  int nthrusters() const { return static_cast<int>(thrusters_.size()); }

 private:
  std::vector<Thruster> thrusters_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> B_;       // unit-thrust wrenches in Σ_0
  Eigen::Matrix<double, Eigen::Dynamic, 6> B_pinv_;  // its pseudo-inverse
  ControllerSettings::DeadBand dead_band_;
};

}  // namespace uvms
