// Thrusters: allocation geometry, inverse thrust curve, thrust lag and base wrench (design §2, §5).
#include "uvms/simulation/thrusters.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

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

Eigen::Matrix<double, 6, Eigen::Dynamic> thruster_matrix(const Model& model) {
  const int n = static_cast<int>(model.thrusters.size());
  Eigen::Matrix<double, 6, Eigen::Dynamic> B(6, n);
  for (int i = 0; i < n; ++i) {
    const Thruster& t = model.thrusters[i];
    B.col(i).head<3>() = t.direction;
    B.col(i).tail<3>() = t.position.cross(t.direction);
  }
  return B;
}

double thrust_to_voltage(const ThrustCurve& curve, double thrust, ActuatorSettings::DeadBand mode) {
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
    case ActuatorSettings::DeadBand::kZero:
      return 0.0;
    case ActuatorSettings::DeadBand::kEdge:
      return v_edge;
    case ActuatorSettings::DeadBand::kNearest:
      break;
  }
  return std::abs(thrust) < std::abs(F_edge - thrust) ? 0.0 : v_edge;
}

ThrusterBank::ThrusterBank(const Model& model, const ActuatorSettings& settings)
    : matrix_(thruster_matrix(model)),
      time_constant_(settings.thruster_time_constant),
      voltages_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.thrusters.size()))),
      thrusts_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.thrusters.size()))) {
  if (!std::isfinite(time_constant_) || time_constant_ < 0.0) {
    throw std::invalid_argument("ThrusterBank: thruster_time_constant must be finite and >= 0");
  }
  curves_.reserve(model.thrusters.size());
  for (const Thruster& t : model.thrusters) curves_.push_back(t.curve);
}

void ThrusterBank::set_voltages(const Eigen::Ref<const Eigen::VectorXd>& voltages) {
  if (voltages.size() != voltages_.size()) {
    throw std::invalid_argument("ThrusterBank::set_voltages: one voltage per thruster expected");
  }
  voltages_ = voltages;
  // without a lag the thrust follows at once
  if (time_constant_ == 0.0) {
    for (int i = 0; i < size(); ++i) thrusts_[i] = curves_[i].thrust(voltages_[i]);
  }
}

void ThrusterBank::step(double h) {
  if (time_constant_ == 0.0) return;
  // exact first-order step towards the curve's thrust for the held voltage
  const double gain = -std::expm1(-h / time_constant_);
  for (int i = 0; i < size(); ++i) {
    thrusts_[i] += gain * (curves_[i].thrust(voltages_[i]) - thrusts_[i]);
  }
}

Vec6 ThrusterBank::base_wrench(const Mat3& R_I0) const { return base_wrench(R_I0, 0.0); }

Vec6 ThrusterBank::base_wrench(const Mat3& R_I0, double dt) const {
  // resultant in Σ_0, then both parts rotated to Σ_I
  Vec6 w_0;
  if (time_constant_ == 0.0 || dt == 0.0) {
    w_0.noalias() = matrix_ * thrusts_;
  } else {
    const double gain = -std::expm1(-dt / time_constant_);
    w_0.setZero();
    for (int i = 0; i < size(); ++i) {
      const double F = thrusts_[i] + gain * (curves_[i].thrust(voltages_[i]) - thrusts_[i]);
      w_0 += F * matrix_.col(i);
    }
  }
  Vec6 w_I;
  w_I.head<3>().noalias() = R_I0 * w_0.head<3>();
  w_I.tail<3>().noalias() = R_I0 * w_0.tail<3>();
  return w_I;
}

}  // namespace uvms
