// Thrusters: the thruster matrix, the base wrench and the thrust lag (design §2, §5).
#include "uvms/simulation/thrusters.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <random>

#include "test_models.hpp"
#include "test_util.hpp"

namespace uvms {
namespace {

TEST(ThrusterMatrix, DefaultModelHasFullRank) {
  const Model model = test::load_test_model("paper_uvms");
  const Eigen::Matrix<double, 6, Eigen::Dynamic> B = thruster_matrix(model);
  ASSERT_EQ(B.cols(), 6);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B);
  EXPECT_EQ(svd.rank(), 6);
  // the weakest axis is roll: the lateral pair's lever of ±0.16 m
  EXPECT_GT(svd.singularValues().minCoeff(), 0.1);
}

TEST(ThrusterBank, BaseWrenchIsTheResultantOfThePointForces) {
  const Model model = test::load_test_model("paper_uvms");
  ThrusterBank bank(model, ActuatorSettings{});
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd v(bank.size());
    for (int i = 0; i < bank.size(); ++i) v[i] = test::uniform(rng, -4.0, 4.0);
    bank.set_voltages(v);
    const Mat3 R = test::random_quaternion(rng).toRotationMatrix();

    // each thruster's force in Σ_I at its point, moments about the vehicle's CoM
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    for (int i = 0; i < bank.size(); ++i) {
      const Thruster& t = model.thrusters[i];
      const Vec3 f = R * t.direction * t.curve.thrust(v[i]);
      force += f;
      moment += (R * t.position).cross(f);
    }
    const Vec6 w = bank.base_wrench(R);
    EXPECT_LT((w.head<3>() - force).norm(), 1e-12 * std::max(1.0, force.norm()));
    EXPECT_LT((w.tail<3>() - moment).norm(), 1e-12 * std::max(1.0, moment.norm()));
  }
}

TEST(ThrusterBank, WithoutLagThrustFollowsAtOnce) {
  const Model model = test::load_test_model("paper_uvms");
  ThrusterBank bank(model, ActuatorSettings{});
  bank.set_voltages(Eigen::VectorXd::Constant(bank.size(), 4.0));
  for (int i = 0; i < bank.size(); ++i) EXPECT_DOUBLE_EQ(bank.thrusts()[i], 15.978);
  bank.set_voltages(Eigen::VectorXd::Constant(bank.size(), 1.0));  // inside the dead band
  EXPECT_EQ(bank.thrusts().norm(), 0.0);
  EXPECT_THROW(bank.set_voltages(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

TEST(ThrusterBank, LagReaches63PercentAfterOneTimeConstant) {
  const Model model = test::load_test_model("paper_uvms");
  ActuatorSettings settings;
  settings.thruster_time_constant = 0.2;
  ThrusterBank bank(model, settings);
  bank.set_voltages(Eigen::VectorXd::Constant(bank.size(), 4.0));
  EXPECT_EQ(bank.thrusts().norm(), 0.0);  // the lag starts from zero thrust
  const double target = model.thrusters[0].curve.max_thrust();
  // the exact discretization does not depend on the step
  for (const double h : {1e-3, 0.05}) {
    ThrusterBank b(model, settings);
    b.set_voltages(Eigen::VectorXd::Constant(b.size(), 4.0));
    const int steps = static_cast<int>(std::lround(0.2 / h));
    for (int k = 0; k < steps; ++k) b.step(h);
    EXPECT_NEAR(b.thrusts()[0] / target, 1.0 - std::exp(-1.0), 1e-12) << "h = " << h;
  }
  // and it settles on the curve
  for (int k = 0; k < 4000; ++k) bank.step(1e-3);
  EXPECT_NEAR(bank.thrusts()[0], target, 1e-6);
}

}  // namespace
}  // namespace uvms
