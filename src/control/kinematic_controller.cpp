// The kinematic baseline (design §7): inverse kinematics at the desired vehicle pose, joint
// servos, and a PD station keeper.
#include "uvms/control/kinematic_controller.hpp"

#include <Eigen/Geometry>

#include "../model/argument_checks.hpp"
#include "uvms/control/rac_controller.hpp"
#include "uvms/kinematics/kinematics.hpp"
#include "uvms/math/rotation.hpp"

namespace uvms {
namespace {
constexpr double kDamping = 1e-3;  // m: damped least squares near singular arms
}  // namespace

KinematicController::KinematicController(const Model& plant_model,
                                         const ControllerSettings& settings,
                                         const TipTrajectory& trajectory, const Vec3& base_position,
                                         const Vec3& base_rpy)
    : model_(controller_model(plant_model, settings)),
      data_(model_),
      state_(model_),
      settings_(settings),
      trajectory_(trajectory),
      base_position_d_(base_position),
      R_d_(rpy_to_matrix(base_rpy)),
      allocation_(model_, settings.dead_band),
      phi_d_(Eigen::VectorXd::Zero(model_.njoints())),
      phi_d_next_(Eigen::VectorXd::Zero(model_.njoints())),
      cmd_(model_.njoints(), allocation_.nthrusters()) {
  state_.r0 = base_position;
  state_.q0 = Eigen::Quaterniond(R_d_);
  for (const Arm& arm : model_.arms) B_arm_.emplace_back(Eigen::MatrixXd::Zero(6, arm.njoints));
}

bool KinematicController::inverse_kinematics(double t, Eigen::VectorXd& phi) {
  detail::check_size("KinematicController::inverse_kinematics", "phi", phi.size(), "njoints",
                     model_.njoints());
  // per arm: Δφ = Bᵀ (B Bᵀ + μ² E₃)⁻¹ e with B the position rows of eq. 3's B
  for (int step = 0; step < kIkMaxSteps; ++step) {
    state_.phi = phi;
    forward_kinematics(model_, data_, state_);
    double worst = 0.0;
    for (int a = 0; a < model_.narms(); ++a) {
      const Arm& arm = model_.arms[a];
      const Vec3 e = trajectory_.position(a, t) - data_.tip_position[a];
      worst = std::max(worst, e.norm());
      Mat6 A;
      arm_jacobians(model_, data_, a, A, B_arm_[a]);
      const auto Bp = B_arm_[a].topRows<3>();
      const Mat3 G = Bp * Bp.transpose() + kDamping * kDamping * Mat3::Identity();
      phi.segment(arm.first_joint, arm.njoints).noalias() += Bp.transpose() * G.ldlt().solve(e);
    }
    if (worst < kIkTolerance) return true;
  }
  return false;
}

const ControlCommand& KinematicController::update(const Measurement& m, int /*k*/, double t) {
  detail::check_size("KinematicController::update", "m.joint_angles", m.joint_angles.size(),
                     "njoints", model_.njoints());
  detail::check_size("KinematicController::update", "m.joint_velocities", m.joint_velocities.size(),
                     "njoints", model_.njoints());
  const double T = settings_.period;
  const KinematicSettings& ks = settings_.kinematic;
  if (first_) phi_d_ = m.joint_angles;
  first_ = false;

  // joint targets now and one period ahead, warm-started from the last solution
  const bool now = inverse_kinematics(t, phi_d_);
  phi_d_next_ = phi_d_;
  const bool next = inverse_kinematics(t + T, phi_d_next_);
  cmd_.events.ik_unconverged = !now || !next;
  cmd_.joint = (phi_d_next_ - phi_d_) / T + ks.joint_gain * (phi_d_ - m.joint_angles);

  // PD station keeping in Σ_I: position error and the rotation vector of R_d R_0ᵀ
  const Mat3 R0 = rpy_to_matrix(m.base_rpy);
  const Eigen::AngleAxisd err(R_d_ * R0.transpose());
  const Vec3 theta = err.angle() * err.axis();
  const Vec3 e_r = base_position_d_ - m.base_position;
  for (int i = 0; i < 3; ++i) {
    cmd_.base_wrench[i] = ks.kp[i] * e_r[i] - ks.kd[i] * m.base_velocity[i];
    cmd_.base_wrench[3 + i] = ks.kp[3 + i] * theta[i] - ks.kd[3 + i] * m.base_velocity[3 + i];
  }
  allocation_.allocate(cmd_.base_wrench, R0, cmd_);
  return cmd_;
}

}  // namespace uvms
