#pragma once
// Helpers shared by the controller tests: a perfect measurement of a state, RAC settings sized for
// any model, and end-tip paths that start where a state's tips are.

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "test_util.hpp"
#include "uvms/control/kinematic_controller.hpp"
#include "uvms/control/settings.hpp"
#include "uvms/control/trajectory.hpp"
#include "uvms/kinematics/kinematics.hpp"
#include "uvms/math/rotation.hpp"
#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"
#include "uvms/simulation/sensors.hpp"

namespace uvms::test {

/// What ideal sensors report for `s`: its pose (attitude as roll-pitch-yaw), twist and joints.
inline Measurement measurement_of(const State& s) {
  Measurement m;
  m.base_position = s.r0;
  m.base_rpy = matrix_to_rpy(s.q0.toRotationMatrix());
  m.base_velocity = s.zeta.head<6>();
  m.joint_angles = s.phi;
  m.joint_velocities = s.zeta.tail(s.zeta.size() - 6);
  return m;
}

/// RAC settings for any number of arms, laid out as the paper's (design §4): Γ and Λ on the
/// vehicle's pose and the tips' positions, zero on the tips' attitudes, which also weigh 0.
inline ControllerSettings rac_settings(const Model& model) {
  ControllerSettings s;
  const int ntask = 6 + 6 * model.narms();
  s.rac.gamma = Eigen::VectorXd::Constant(ntask, 0.05);
  s.rac.lambda = Eigen::VectorXd::Constant(ntask, 0.1);
  s.rac.task_weights = Eigen::VectorXd::Ones(ntask);
  for (int a = 0; a < model.narms(); ++a) {
    s.rac.gamma.segment<3>(9 + 6 * a).setZero();
    s.rac.lambda.segment<3>(9 + 6 * a).setZero();
    s.rac.task_weights.segment<3>(9 + 6 * a).setZero();
  }
  return s;
}

/// Paths from the tips of `s` to where they would be with each arm's joints turned by up to
/// `angle` rad more (reachable targets), with the time law and timing of `timing` (its
/// displacement is replaced). An arm of fewer than three joints, which cannot follow a straight
/// line in space, holds its tip still.
inline TipTrajectory tip_paths(const Model& model, const State& s, double angle, std::mt19937& rng,
                               TrajectorySettings timing) {
  Data data(model);
  State moved = s;
  for (int j = 0; j < model.njoints(); ++j) moved.phi[j] += uniform(rng, -angle, angle);
  forward_kinematics(model, data, moved);
  const std::vector<Vec3> targets = data.tip_position;
  forward_kinematics(model, data, s);
  timing.displacement.clear();
  for (int a = 0; a < model.narms(); ++a) {
    timing.displacement.push_back(
        model.arms[a].njoints >= 3 ? Vec3(targets[a] - data.tip_position[a]) : Vec3::Zero());
  }
  return TipTrajectory(data.tip_position, timing);
}

/// The smallest singular value of the position rows of each arm's B (eq. 3) at `s`, over the
/// arms of three joints or more, m/rad.
inline double smallest_arm_singular_value(const Model& model, const State& s) {
  Data data(model);
  forward_kinematics(model, data, s);
  double smallest = std::numeric_limits<double>::infinity();
  for (int a = 0; a < model.narms(); ++a) {
    if (model.arms[a].njoints < 3) continue;
    Mat6 A;
    Eigen::MatrixXd B(6, model.arms[a].njoints);
    arm_jacobians(model, data, a, A, B);
    const Eigen::MatrixXd Bp = B.topRows<3>();
    smallest = std::min(smallest, Eigen::JacobiSVD<Eigen::MatrixXd>(Bp).singularValues()[2]);
  }
  return smallest;
}

/// A pose with |pitch| ≤ 1 rad, away from the roll-pitch-yaw singularity, at rest: a station to
/// keep; the joints within 0.3 rad of the model's reference configuration and every arm of three
/// joints or more at least 0.02 m/rad from a singular configuration, so that tip paths of a few
/// centimetres stay reachable and the inverse kinematics converges.
inline State station_state(const Model& model, std::mt19937& rng) {
  State s(model);
  s.r0 = random_vec3(rng, 1.0);
  s.q0 = Eigen::Quaterniond(rpy_to_matrix(
      Vec3(uniform(rng, -3.0, 3.0), uniform(rng, -1.0, 1.0), uniform(rng, -3.0, 3.0))));
  for (int attempt = 0; attempt < 1000; ++attempt) {
    for (int j = 0; j < model.njoints(); ++j) {
      s.phi[j] = model.reference_angles[j] + uniform(rng, -0.3, 0.3);
    }
    if (smallest_arm_singular_value(model, s) >= 0.02) return s;
  }
  throw std::runtime_error("station_state: no regular arm configuration near the reference");
}

/// Paths as tip_paths() draws them, drawn again until the inverse kinematics follows them (every
/// tip within 1e-10 m of its path) through regular configurations (every arm of three joints or
/// more at least 0.01 m/rad from singular) at every multiple of T in [0, t_end], with the vehicle
/// at `station`: paths that a zero tracking error can follow.
inline TipTrajectory regular_tip_paths(const Model& model, const State& station, double angle,
                                       std::mt19937& rng, const TrajectorySettings& timing,
                                       double T, double t_end) {
  const Vec3 rpy = matrix_to_rpy(station.q0.toRotationMatrix());
  Data data(model);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const TipTrajectory paths = tip_paths(model, station, angle, rng, timing);
    KinematicController ik(model, ControllerSettings{}, paths, station.r0, rpy);
    State s = station;
    bool regular = true;
    for (int k = 0; regular && k * T <= t_end; ++k) {
      ik.inverse_kinematics(k * T, s.phi);
      forward_kinematics(model, data, s);
      for (int a = 0; a < model.narms(); ++a) {
        regular = regular && (data.tip_position[a] - paths.position(a, k * T)).norm() < 1e-10;
      }
      regular = regular && smallest_arm_singular_value(model, s) >= 0.01;
    }
    if (regular) return paths;
  }
  throw std::runtime_error("regular_tip_paths: no path away from singular configurations");
}

}  // namespace uvms::test
