#pragma once
/// \file
/// Settings of the trajectories and controllers (design §4, §7); scenario files set them
/// (docs/scenario_format.md).

#include <Eigen/Core>
#include <array>
#include <numbers>
#include <vector>

#include "uvms/math/types.hpp"

namespace uvms {

/// End-tip paths: straight lines from the initial tip positions to initial + displacement.
struct TrajectorySettings {
  enum class TimeLaw { kQuintic, kLinear };
  /// The names in scenario files and summary.json, in the enum's order (one table for the
  /// reader, the writer and the tool).
  static constexpr std::array<const char*, 2> kTimeLawNames = {"quintic", "linear"};
  TimeLaw time_law = TimeLaw::kQuintic;  ///< s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, or s = τ
  double start = 0.0;                    ///< s, when the motion starts
  double duration = 15.0;                ///< s, how long it lasts
  std::vector<Vec3> displacement;        ///< Δp per arm (model order), Σ_I, m
};

/// Digital resolved acceleration control (eq. 16-19, design §4).
struct RacSettings {
  enum class SdotEstimator { kModel, kMomentumDifference };
  enum class JointMode { kVelocity, kTorque };
  static constexpr std::array<const char*, 2> kSdotEstimatorNames = {"model",
                                                                     "momentum_difference"};
  static constexpr std::array<const char*, 2> kJointModeNames = {"velocity", "torque"};
  /// Γ: position/attitude feedback of eq. 19, 6 + 6 narms entries (vehicle, then each end-tip).
  Eigen::VectorXd gamma;
  /// Λ: velocity feedback of eq. 18, same layout.
  Eigen::VectorXd lambda;
  /// Row weights of the task (same layout): default vehicle 1, end-tip position 1, attitude 0.
  Eigen::VectorXd task_weights;
  SdotEstimator sdot_estimator = SdotEstimator::kModel;
  double momentum_filter_hz = 0.0;  ///< first-order filter on the momentum difference; 0 = none
  bool wdot_term = true;            ///< include −(W(k) − W(k−1)) v(k) in eq. 18
  double sr_threshold = 1e-3;       ///< singular value below which damping starts (weighted W)
  double sr_damping = 1e-2;         ///< damping λ reached as the smallest singular value goes to 0
  bool clamp_base = false;       ///< clamp the vehicle block of ν_d and α_d to the limits below
  double max_base_speed = 0.05;  ///< m/s
  double max_base_rate = std::numbers::pi / 18;           ///< rad/s
  double max_base_accel = 0.0083;                         ///< m/s²
  double max_base_angular_accel = std::numbers::pi / 72;  ///< rad/s²
  JointMode joint_mode = JointMode::kVelocity;
  /// At k = 0, take the thrust of the last period to be the one that cancels the controller
  /// model's gravity and buoyancy — a vehicle already in station keeping when the run starts, as
  /// in the paper's experiments — instead of zero (a vehicle released at t = 0).
  bool start_trimmed = true;
};

/// The kinematic baseline (design §7): inverse kinematics assuming the vehicle holds its desired
/// pose, joint servos tracking the result, the vehicle station-keeping by a PD law.
/// The defaults are case 1's (scenarios/case1.yaml).
struct KinematicSettings {
  /// Vehicle PD, proportional: N/m (position), N m/rad (attitude).
  Vec6 kp = (Vec6() << 40.0, 40.0, 40.0, 20.0, 20.0, 20.0).finished();
  /// Vehicle PD, derivative: N s/m, N m s/rad.
  Vec6 kd = (Vec6() << 120.0, 120.0, 120.0, 10.0, 10.0, 10.0).finished();
  double joint_gain = 5.0;  ///< 1/s: φ̇_cmd = φ̇_d + joint_gain (φ_d − φ)
};

/// The controller and its own model (design §0: it may differ from the plant's).
struct ControllerSettings {
  enum class Type { kRac, kKinematic };
  /// How the inverse thrust curve rounds a demand inside the dead band's jump (design §2,
  /// uvms/control/inverse_thrust.hpp).
  enum class DeadBand { kNearest, kZero, kEdge };
  static constexpr std::array<const char*, 2> kTypeNames = {"rac", "kinematic"};
  static constexpr std::array<const char*, 3> kDeadBandNames = {"nearest", "zero", "edge"};
  Type type = Type::kRac;
  DeadBand dead_band = DeadBand::kNearest;
  double period = 0.05;  ///< T, s
  double delay = 0.0;    ///< computation delay d: a command from the sample at kT acts from kT + d
  double added_mass_scale = 1.0;  ///< controller model's added mass and inertia / the plant's
  double drag_scale = 1.0;        ///< controller model's drag coefficients / the plant's
  RacSettings rac;
  KinematicSettings kinematic;
};

}  // namespace uvms
