// Kinematics (eq. 1-3, 6-7): tip positions of the default robot and Jacobians against finite
// differences, on every test model.
#include "uvms/kinematics/kinematics.hpp"

#include <gtest/gtest.h>

#include "test_models.hpp"
#include "test_util.hpp"
#include "uvms/math/rotation.hpp"

namespace uvms {
namespace {

Vec3 angular_velocity_from(const Mat3& R_minus, const Mat3& R_plus, const Mat3& R, double dt) {
  const Mat3 W = (R_plus - R_minus) / (2 * dt) * R.transpose();
  return {W(2, 1), W(0, 2), W(1, 0)};
}

// design §2: case 1's initial angles put the tips at (0.810, ±0.450, 0.100) in Σ_I
TEST(Kinematics, DefaultRobotTipsAtCase1Start) {
  const Model model = test::load_test_model("paper_uvms");
  Data data(model);
  State state(model);
  state.phi = model.reference_angles;
  forward_kinematics(model, data, state);
  ASSERT_EQ(model.narms(), 2);
  EXPECT_LT((data.tip_position[0] - Vec3(0.810, 0.450, 0.100)).norm(), 1e-3);
  EXPECT_LT((data.tip_position[1] - Vec3(0.810, -0.450, 0.100)).norm(), 1e-3);
  // zero angles: the arms point straight forward, 0.093 + 0.305 + 0.335 ahead of the shoulder
  state.phi.setZero();
  forward_kinematics(model, data, state);
  EXPECT_LT((data.tip_position[0] - Vec3(0.435 + 0.733, 0.15, 0.10)).norm(), 1e-12);
  EXPECT_LT((data.tip_position[1] - Vec3(0.435 + 0.733, -0.15, 0.10)).norm(), 1e-12);
}

class KinematicsOnModel : public ::testing::TestWithParam<std::string> {};

TEST_P(KinematicsOnModel, BodyVelocitiesMatchFiniteDifferences) {
  const Model model = test::load_test_model(GetParam());
  Data data(model), dm(model), dp(model);
  std::mt19937 rng(3);
  const double dt = 1e-6;
  for (int n = 0; n < 20; ++n) {
    const State s = test::random_state(model, rng);
    forward_kinematics(model, data, s);
    forward_velocities(model, data, s);
    forward_kinematics(model, dm, test::advance(s, -dt));
    forward_kinematics(model, dp, test::advance(s, dt));
    for (int i = 0; i < model.nbodies(); ++i) {
      const BodyData &b = data.bodies[i], &bm = dm.bodies[i], &bp = dp.bodies[i];
      EXPECT_LT((b.v - (bp.r - bm.r) / (2 * dt)).norm(), 1e-7) << "body " << i;
      EXPECT_LT((b.v_p - (bp.p - bm.p) / (2 * dt)).norm(), 1e-7) << "body " << i;
      EXPECT_LT((b.omega - angular_velocity_from(bm.R, bp.R, b.R, dt)).norm(), 1e-7)
          << "body " << i;
    }
  }
}

TEST_P(KinematicsOnModel, EndTipJacobiansMatchFiniteDifferences) {
  const Model model = test::load_test_model(GetParam());
  Data data(model), dm(model), dp(model);
  std::mt19937 rng(4);
  const double dt = 1e-6;
  for (int n = 0; n < 20; ++n) {
    const State s = test::random_state(model, rng);
    forward_kinematics(model, data, s);
    forward_kinematics(model, dm, test::advance(s, -dt));
    forward_kinematics(model, dp, test::advance(s, dt));
    for (int a = 0; a < model.narms(); ++a) {
      const Arm& arm = model.arms[a];
      Mat6 A;
      Eigen::MatrixXd B(6, arm.njoints);
      arm_jacobians(model, data, a, A, B);
      const Vec6 nu_e = A * s.zeta.head<6>() + B * s.zeta.segment(6 + arm.first_joint, arm.njoints);
      const Vec3 p_dot = (dp.tip_position[a] - dm.tip_position[a]) / (2 * dt);
      const Vec3 w_e = angular_velocity_from(dm.tip_R[a], dp.tip_R[a], data.tip_R[a], dt);
      EXPECT_LT((nu_e.head<3>() - p_dot).norm(), 1e-7) << "arm " << a;
      EXPECT_LT((nu_e.tail<3>() - w_e).norm(), 1e-7) << "arm " << a;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllModels, KinematicsOnModel,
                         ::testing::ValuesIn(test::test_model_names()));

}  // namespace
}  // namespace uvms
