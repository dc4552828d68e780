// Thruster allocation: a wrench within the thrusters' ranges comes back from the thrusts it is
// split into (six independent thrusters: B B⁺ = E₆), at any vehicle attitude; and a model without
// thrusters is refused by the allocation and by both controllers that use it, since neither can
// act on the vehicle without them.
#include "uvms/control/thruster_allocation.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

#include "uvms/control/kinematic_controller.hpp"
#include "uvms/control/rac_controller.hpp"
#include "uvms/kinematics/kinematics.hpp"
#include "uvms/math/rotation.hpp"
#include "uvms/model/data.hpp"
#include "uvms/model/state.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms {
namespace {

TEST(ThrusterAllocation, AWrenchWithinRangeComesBackFromItsThrusts) {
  const Scenario sc = load_scenario("case1");
  ASSERT_EQ(sc.model.thrusters.size(), 6u);
  const ThrusterAllocation allocation(sc.model, sc.actuators.dead_band);
  ControlCommand cmd(sc.model.njoints(), allocation.nthrusters());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Mat3 R = rpy_to_matrix(Vec3(unit(rng), 0.5 * unit(rng), 3.0 * unit(rng)));
    // small enough that no thrust reaches its range: nothing is clamped
    Vec6 u0;
    for (int i = 0; i < 6; ++i) u0[i] = (i < 3 ? 2.0 : 0.3) * unit(rng);
    allocation.allocate(u0, R, cmd);
    for (int i = 0; i < 6; ++i) ASSERT_EQ(cmd.thruster_saturated[i], 0) << "trial " << trial;
    const Vec6 back = allocation.wrench(cmd.thrusts, R);
    EXPECT_LT((back - u0).norm(), 1e-12 * (1.0 + u0.norm())) << "trial " << trial;
  }
}

// the scenario's model with its thrusters taken away
Scenario without_thrusters() {
  Scenario sc = load_scenario("case1");
  sc.model.thrusters.clear();
  return sc;
}

TEST(ThrusterAllocation, AModelWithoutThrustersIsRefused) {
  const Scenario sc = without_thrusters();
  try {
    const ThrusterAllocation allocation(sc.model, sc.actuators.dead_band);
    FAIL() << "no exception for a model without thrusters";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'" + sc.model.name + "'"), std::string::npos) << what;
    EXPECT_NE(what.find("no thrusters"), std::string::npos) << what;
  }
}

TEST(ThrusterAllocation, BothControllersRefuseAModelWithoutThrusters) {
  const Scenario sc = without_thrusters();
  Data data(sc.model);
  State state(sc.model);
  state.phi = sc.joint_angles;
  state.r0 = sc.base_position;
  state.q0 = Eigen::Quaterniond(rpy_to_matrix(sc.base_rpy));
  forward_kinematics(sc.model, data, state);
  const TipTrajectory trajectory(data.tip_position, sc.trajectory);
  EXPECT_THROW(RacController(sc.model, sc.controller, trajectory, sc.base_position, sc.base_rpy,
                             sc.actuators.dead_band),
               std::invalid_argument);
  EXPECT_THROW(KinematicController(sc.model, sc.controller, trajectory, sc.base_position,
                                   sc.base_rpy, sc.actuators.dead_band),
               std::invalid_argument);
}

}  // namespace
}  // namespace uvms
