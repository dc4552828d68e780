// The inverse thrust curve and its dead-band rounding (design §2).
#include "uvms/control/inverse_thrust.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uvms {
namespace {

// F(v) = a₂v² + a₁v + a₀ of one branch
double branch_thrust(const Eigen::Vector3d& a, double v) { return (a[0] * v + a[1]) * v + a[2]; }

// the root of a₂v² + a₁v + a₀ = F on the branch's increasing side, where the slope 2a₂v + a₁ is
// +√disc; written so that neither form cancels (and a₂ = 0 needs no special case when a₁ > 0)
double branch_voltage(const Eigen::Vector3d& a, double thrust) {
  const double c = a[2] - thrust;
  const double disc = std::max(0.0, a[1] * a[1] - 4.0 * a[0] * c);
  const double root = std::sqrt(disc);
  if (a[1] > 0.0) return 2.0 * c / (-a[1] - root);
  return (-a[1] + root) / (2.0 * a[0]);
}

}  // namespace

double thrust_to_voltage(const ThrustCurve& curve, double thrust,
                         ControllerSettings::DeadBand mode) {
  if (std::isnan(thrust)) return thrust;
  const double vmax = curve.max_voltage;
  const double db = curve.dead_band;
  // the first voltages beyond the band, where the curve returns the edge thrusts
  const double v_plus = std::nextafter(db, std::numeric_limits<double>::infinity());
  const double v_minus = -v_plus;
  const double F_plus = branch_thrust(curve.forward, v_plus);
  const double F_minus = branch_thrust(curve.reverse, v_minus);

  // saturation
  if (thrust >= curve.max_thrust()) return vmax;
  if (thrust <= curve.min_thrust()) return -vmax;

  // outside the jump: invert the branch, kept beyond the band against round-off
  if (thrust >= F_plus && thrust > 0.0) {
    return std::min(vmax, std::max(v_plus, branch_voltage(curve.forward, thrust)));
  }
  if (thrust <= F_minus && thrust < 0.0) {
    return std::max(-vmax, std::min(v_minus, branch_voltage(curve.reverse, thrust)));
  }

  // inside the jump
  if (thrust == 0.0) return 0.0;
  const double F_edge = thrust > 0.0 ? F_plus : F_minus;
  const double v_edge = thrust > 0.0 ? v_plus : v_minus;
  switch (mode) {
    case ControllerSettings::DeadBand::kZero:
      return 0.0;
    case ControllerSettings::DeadBand::kEdge:
      return v_edge;
    case ControllerSettings::DeadBand::kNearest:
      break;
  }
  return std::abs(thrust) < std::abs(F_edge - thrust) ? 0.0 : v_edge;
}

}  // namespace uvms
