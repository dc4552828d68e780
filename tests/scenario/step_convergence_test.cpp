// Convergence in the integration step (design §3: default h = 1 ms): case 1's end-tip trajectory
// with h = 1 ms against h = 0.1 ms, logged row by row at the controller ticks, must agree to
// 1e-5 m. Here with the plant smooth between ticks — joints in torque mode (commands held over
// the tick, no servo loop sampled at h) and a thrust curve without a dead band — so the
// comparison measures the integrator. (With the default velocity-mode servos the plant is only
// first order in h, because the PI loop is evaluated once per step; and the dead band makes runs
// that differ by ~1e-6 m part by ~5e-5 m. Both are open work: see bench/README.md.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "uvms/scenario/runner.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms {
namespace {

constexpr double kTolerance = 1e-5;  // m

struct Difference {
  double max = 0.0;  // m, over every tick, arm and axis
  double t = 0.0;    // s, where it occurs
};

// the largest end-tip position difference between two runs of one scenario at different steps
Difference tip_difference(const Scenario& coarse, const Scenario& fine) {
  const RunLog a = run_scenario(coarse);
  const RunLog b = run_scenario(fine);
  EXPECT_EQ(a.rows(), b.rows());
  std::vector<int> columns;
  for (int arm = 0; arm < coarse.model.narms(); ++arm) {
    for (const char* axis : {"x", "y", "z"}) {
      columns.push_back(a.column("tip" + a.arm_tag(arm) + "_" + axis + "_m"));
    }
  }
  Difference d;
  for (int r = 0; r < std::min(a.rows(), b.rows()); ++r) {
    EXPECT_NEAR(a(r, a.column("t_s")), b(r, b.column("t_s")), 1e-9);  // n h, rounded
    for (int c : columns) {
      const double e = std::abs(a(r, c) - b(r, c));
      if (e > d.max) d = {e, a(r, a.column("t_s"))};
    }
  }
  return d;
}

// the same comparison with the plant smooth between ticks: joint torques from the controller
// (held over the tick like the thrusts) and thrust proportional to voltage (no dead band)
TEST(StepConvergence, RigidPlantAt1msMatches0_1ms) {
  auto smooth = [](Scenario sc) {
    for (Thruster& t : sc.model.thrusters) {
      t.curve.dead_band = 0.0;
      t.curve.forward = {0.0, 4.0, 0.0};  // N per V: 16 N at 4 V
      t.curve.reverse = {0.0, 2.2, 0.0};  // -8.8 N at -4 V
    }
    return sc;
  };
  const Scenario coarse = smooth(load_scenario("case1", {"controller.rac.joint_mode=torque"}));
  const Scenario fine =
      smooth(load_scenario("case1", {"controller.rac.joint_mode=torque", "step=0.0001"}));
  const Difference d = tip_difference(coarse, fine);
  std::printf(
      "[ step    ] case1, torque mode, no dead band, h = 1 ms vs 0.1 ms: max tip "
      "difference %.3g m at t = %g s\n",
      d.max, d.t);
  EXPECT_LE(d.max, kTolerance) << "at t = " << d.t << " s";
}

}  // namespace
}  // namespace uvms
