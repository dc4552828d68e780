// Thruster allocation: wrench → thrusts → voltages (design §4).
#include "uvms/control/thruster_allocation.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <stdexcept>
#include <string>

#include "../model/argument_checks.hpp"
#include "uvms/control/inverse_thrust.hpp"
#include "uvms/simulation/thrusters.hpp"

namespace uvms {

ThrusterAllocation::ThrusterAllocation(const Model& model, ControllerSettings::DeadBand dead_band)
    : thrusters_(model.thrusters), B_(thruster_matrix(model)), dead_band_(dead_band) {
  // no thrusters, no wrench on the vehicle: a controller cannot keep its station (and the
  // decomposition of a 6 × 0 matrix is not defined)
  if (thrusters_.empty()) {
    throw std::invalid_argument("ThrusterAllocation: model '" + model.name +
                                "' has no thrusters; the controllers command the vehicle "
                                "through at least one");
  }
  B_pinv_ = B_.completeOrthogonalDecomposition().pseudoInverse();
}

void ThrusterAllocation::allocate(const Vec6& u0, const Mat3& R_I0, ControlCommand& cmd) const {
  detail::check_size("ThrusterAllocation::allocate", "cmd.voltages", cmd.voltages.size(),
                     "nthrusters", nthrusters());
  detail::check_size("ThrusterAllocation::allocate", "cmd.thruster_saturated",
                     static_cast<Eigen::Index>(cmd.thruster_saturated.size()), "nthrusters",
                     nthrusters());
  // the wrench in Σ_0, split over the thrusters
  Vec6 w_body;
  w_body.head<3>().noalias() = R_I0.transpose() * u0.head<3>();
  w_body.tail<3>().noalias() = R_I0.transpose() * u0.tail<3>();
  cmd.thrusts.noalias() = B_pinv_ * w_body;
  // each thrust to its asymmetric range, then through the inverse curve
  for (int i = 0; i < nthrusters(); ++i) {
    const ThrustCurve& curve = thrusters_[i].curve;
    const double lo = curve.min_thrust(), hi = curve.max_thrust();
    const double F = cmd.thrusts[i];
    cmd.thruster_saturated[i] = (F > hi || F < lo) ? 1 : 0;
    cmd.thrusts[i] = std::clamp(F, lo, hi);
    cmd.voltages[i] = thrust_to_voltage(curve, cmd.thrusts[i], dead_band_);
  }
}

Vec6 ThrusterAllocation::wrench(const Eigen::VectorXd& thrusts, const Mat3& R_I0) const {
  detail::check_size("ThrusterAllocation::wrench", "thrusts", thrusts.size(), "nthrusters",
                     nthrusters());
  const Vec6 w_body = B_ * thrusts;
  Vec6 w;
  w << R_I0 * w_body.head<3>(), R_I0 * w_body.tail<3>();
  return w;
}

}  // namespace uvms
