// The kinematic baseline (design §7), on every test model: its law
// φ̇_cmd = φ̇_d + k_φ (φ_d − φ), u_0 = [K_p,r e_r − K_d,r ṙ_0; K_p,ψ θ − K_d,ψ ω_0]:
// - with zero error the joint command is the feed-forward, which carries the tips in one period
//   onto the next point of their paths, and the vehicle at rest at its station gets no wrench;
// - a joint error adds k_φ (φ_d − φ) to the command: back toward the target;
// - the station keeper's force and torque point back toward the set point (the torque turns the
//   vehicle so that its attitude error shrinks, by the shorter way) and its damping opposes the
//   vehicle's motion.
#include "uvms/control/kinematic_controller.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "controller_test_util.hpp"
#include "test_models.hpp"
#include "test_util.hpp"
#include "uvms/kinematics/kinematics.hpp"
#include "uvms/math/rotation.hpp"

namespace uvms {
namespace {

class KinematicOnModel : public ::testing::TestWithParam<std::string> {};

TEST_P(KinematicOnModel, ZeroErrorCommandIsTheFeedForward) {
  const Model model = test::load_test_model(GetParam());
  std::mt19937 rng(41);
  ControllerSettings settings;
  settings.type = ControllerSettings::Type::kKinematic;
  const double T = settings.period;
  TrajectorySettings timing;
  timing.start = 0.2;
  timing.duration = 1.5;
  const State station = test::station_state(model, rng);
  const Vec3 rpy_d = matrix_to_rpy(station.q0.toRotationMatrix());
  const double t_end = timing.start + timing.duration + 0.3;
  const TipTrajectory paths =
      test::regular_tip_paths(model, station, 0.2, rng, timing, T, t_end + T);
  KinematicController controller(model, settings, paths, station.r0, rpy_d);
  // a twin whose inverse kinematics follows the same warm-started sequence: the joint targets
  KinematicController twin(model, settings, paths, station.r0, rpy_d);
  Data data(model);
  Eigen::VectorXd phi_d = station.phi;
  double largest = 0.0;
  for (int k = 0; k * T < t_end; ++k) {
    const double t = k * T;
    twin.inverse_kinematics(t, phi_d);
    State s = station;  // at its station, at rest, the joints on target
    s.phi = phi_d;
    const ControlCommand& cmd = controller.update(test::measurement_of(s), k, t);
    EXPECT_LT(cmd.base_wrench.norm(), 1e-9) << "t = " << t;
    EXPECT_FALSE(cmd.events.ik_unconverged) << "t = " << t;
    // one period of the command puts every tip on its path at t + T
    s.phi += T * cmd.joint;
    forward_kinematics(model, data, s);
    for (int a = 0; a < model.narms(); ++a) {
      EXPECT_LT((data.tip_position[a] - paths.position(a, t + T)).norm(), 1e-9)
          << "t = " << t << ", arm " << a;
    }
    largest = std::max(largest, cmd.joint.norm());
  }
  EXPECT_GT(largest, 0.01);  // the paths do move the joints
}

TEST_P(KinematicOnModel, JointGainActsOnTheErrorTowardTheTarget) {
  const Model model = test::load_test_model(GetParam());
  std::mt19937 rng(42);
  ControllerSettings settings;
  settings.type = ControllerSettings::Type::kKinematic;
  settings.kinematic.joint_gain = 3.0;
  const double T = settings.period;
  TrajectorySettings timing;
  timing.start = 0.1;
  timing.duration = 1.0;
  const State station = test::station_state(model, rng);
  const Vec3 rpy_d = matrix_to_rpy(station.q0.toRotationMatrix());
  const TipTrajectory paths = test::tip_paths(model, station, 0.2, rng, timing);
  // two controllers with the same history, the second one measuring the joints off by δ at k
  KinematicController exact(model, settings, paths, station.r0, rpy_d);
  KinematicController off(model, settings, paths, station.r0, rpy_d);
  KinematicController twin(model, settings, paths, station.r0, rpy_d);
  Eigen::VectorXd phi_d = station.phi;
  for (int k = 0; k < 12; ++k) {
    const double t = k * T;
    twin.inverse_kinematics(t, phi_d);
    State s = station;
    s.phi = phi_d;
    const Eigen::VectorXd zero_error = exact.update(test::measurement_of(s), k, t).joint;
    Eigen::VectorXd delta(model.njoints());
    for (int j = 0; j < model.njoints(); ++j) delta[j] = test::uniform(rng, -0.05, 0.05);
    if (k > 0) s.phi += delta;  // k = 0 sets where the targets start from
    const Eigen::VectorXd with_error = off.update(test::measurement_of(s), k, t).joint;
    if (k == 0) continue;
    const Eigen::VectorXd feedback = with_error - zero_error;
    EXPECT_LT((feedback + settings.kinematic.joint_gain * delta).norm(), 1e-9) << "t = " << t;
    EXPECT_LT(feedback.dot(delta), 0.0) << "t = " << t;
  }
}

TEST_P(KinematicOnModel, EventsSayWhenATargetIsOutOfReach) {
  const Model model = test::load_test_model(GetParam());
  std::mt19937 rng(44);
  ControllerSettings settings;
  settings.type = ControllerSettings::Type::kKinematic;
  const State station = test::station_state(model, rng);
  const Vec3 rpy_d = matrix_to_rpy(station.q0.toRotationMatrix());
  Data data(model);
  forward_kinematics(model, data, station);
  // every tip held still until t = 1, then sent 100 m away, beyond any arm's reach, by t = 2
  TrajectorySettings timing;
  timing.start = 1.0;
  timing.duration = 1.0;
  timing.displacement.assign(model.narms(), Vec3(100.0, 0.0, 0.0));
  const TipTrajectory far(data.tip_position, timing);
  KinematicController controller(model, settings, far, station.r0, rpy_d);
  // at t = 0 the tips are on their paths; at t = 3 no joint angles put them there
  EXPECT_FALSE(controller.update(test::measurement_of(station), 0, 0.0).events.ik_unconverged);
  EXPECT_TRUE(controller.update(test::measurement_of(station), 60, 3.0).events.ik_unconverged);
  Eigen::VectorXd phi = station.phi;
  EXPECT_TRUE(controller.inverse_kinematics(0.0, phi));
  EXPECT_FALSE(controller.inverse_kinematics(3.0, phi));
  EXPECT_TRUE(phi.allFinite());
}

INSTANTIATE_TEST_SUITE_P(AllModels, KinematicOnModel,
                         ::testing::ValuesIn(test::test_model_names()));

// the angle of the rotation R_d R_0ᵀ still to go
double attitude_error(const Mat3& R_d, const Mat3& R0) {
  return Eigen::AngleAxisd(R_d * R0.transpose()).angle();
}

TEST(KinematicController, StationKeeperPushesBackTowardTheSetPoint) {
  const Model model = test::load_test_model("paper_uvms");
  std::mt19937 rng(43);
  ControllerSettings settings;
  settings.type = ControllerSettings::Type::kKinematic;
  const KinematicSettings& ks = settings.kinematic;
  State station(model);
  station.phi = model.reference_angles;
  TrajectorySettings timing;
  timing.start = 100.0;  // the tips hold still
  const TipTrajectory paths = test::tip_paths(model, station, 0.1, rng, timing);
  for (int n = 0; n < 20; ++n) {
    const Vec3 r_d = test::random_vec3(rng, 1.0);
    const Mat3 R_d = test::station_state(model, rng).q0.toRotationMatrix();
    KinematicController controller(model, settings, paths, r_d, matrix_to_rpy(R_d));
    // displaced by e and turned by θ₀ (Σ_I, up to 3 rad) away from the station, at rest
    const Vec3 e = test::random_vec3(rng, 0.1);
    Vec3 theta0 = test::random_vec3(rng, 1.0);
    theta0 *= test::uniform(rng, 0.01, 3.0) / theta0.norm();
    const Mat3 R0 = Eigen::AngleAxisd(theta0.norm(), theta0.normalized()).toRotationMatrix() * R_d;
    State s = station;
    s.r0 = r_d + e;
    s.q0 = Eigen::Quaterniond(R0);
    const Vec6 u0 = controller.update(test::measurement_of(s), 0, 0.0).base_wrench;
    // force back along −e, K_p,r each axis
    EXPECT_LT(u0.head<3>().dot(e), 0.0) << "sample " << n;
    EXPECT_LT((u0.head<3>() + ks.kp.head<3>().cwiseProduct(e)).norm(), 1e-9) << "sample " << n;
    // torque along −θ₀, K_p,ψ each axis, and turning about it shrinks the error
    EXPECT_LT((u0.tail<3>() + ks.kp.tail<3>().cwiseProduct(theta0)).norm(), 1e-8) << "sample " << n;
    const Vec3 tau = u0.tail<3>();
    const Mat3 turned = Eigen::AngleAxisd(1e-3, tau.normalized()).toRotationMatrix() * R0;
    EXPECT_LT(attitude_error(R_d, turned), attitude_error(R_d, R0)) << "sample " << n;

    // at the station, moving: the damping opposes the motion
    State moving = station;
    moving.r0 = r_d;
    moving.q0 = Eigen::Quaterniond(R_d);
    moving.zeta.head<3>() = test::random_vec3(rng, 0.3);
    moving.zeta.segment<3>(3) = test::random_vec3(rng, 0.5);
    const Vec6 damping = controller.update(test::measurement_of(moving), 1, 0.05).base_wrench;
    EXPECT_LT(damping.head<3>().dot(moving.zeta.head<3>()), 0.0) << "sample " << n;
    EXPECT_LT(damping.tail<3>().dot(moving.zeta.segment<3>(3)), 0.0) << "sample " << n;
    const Vec6 expected = -ks.kd.cwiseProduct(moving.zeta.head<6>());
    EXPECT_LT((damping - expected).norm(), 1e-8) << "sample " << n;
  }
}

}  // namespace
}  // namespace uvms
