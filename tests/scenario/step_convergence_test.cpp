// Convergence in the integration step (issue 5): the built-in cases at their default step h
// against a run at h/10, end-tips compared row by row at the controller ticks, must agree to
// 1e-5 m; and the commands of the fine run, replayed open loop at h, isolate the integrator's
// share. (The full study over several steps: build/bench/uvms_step_study, bench/README.md.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "uvms/control/command_replay.hpp"
#include "uvms/scenario/runner.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms {
namespace {

constexpr double kTolerance = 1e-5;  // m

struct Difference {
  double max = 0.0;  // m, over every tick and arm
  double t = 0.0;    // s, where it occurs
};

// the largest distance between the end-tips of two logs of the same ticks
Difference tip_difference(const RunLog& a, const RunLog& b) {
  EXPECT_EQ(a.rows(), b.rows());
  Difference d;
  for (int r = 0; r < std::min(a.rows(), b.rows()); ++r) {
    EXPECT_NEAR(a(r, a.layout().t), b(r, b.layout().t), 1e-9);  // n h, rounded
    for (const int c : a.layout().tip) {
      double e2 = 0.0;
      for (int i = 0; i < 3; ++i) e2 += std::pow(a(r, c + i) - b(r, c + i), 2);
      if (std::sqrt(e2) > d.max) d = {std::sqrt(e2), a(r, a.layout().t)};
    }
  }
  return d;
}

// the scenario at a tenth of its default step
Scenario finer(const std::string& name) {
  const Scenario sc = load_scenario(name);
  char step[64];
  std::snprintf(step, sizeof step, "step=%.17g", sc.step / 10.0);
  return load_scenario(name, {step});
}

class DefaultStep : public testing::TestWithParam<const char*> {};

TEST_P(DefaultStep, EndTipsMatchATenTimesFinerStep) {
  const Scenario coarse = load_scenario(GetParam());
  const Scenario fine = finer(GetParam());
  std::unique_ptr<Controller> controller = make_controller(fine);
  CommandRecorder recorder(*controller);
  const RunLog fine_log = run_scenario(fine, recorder);

  // closed loop: the criterion
  const Difference closed = tip_difference(run_scenario(coarse), fine_log);
  // the fine run's commands replayed at the coarse step: the integrator's error alone
  CommandReplay replay(recorder.commands());
  const Difference replayed = tip_difference(run_scenario(coarse, replay), fine_log);
  std::printf(
      "[ step    ] %s, h = %g s vs %g s: max tip difference %.3g m closed loop (t = %g s), "
      "%.3g m replayed (t = %g s)\n",
      GetParam(), coarse.step, fine.step, closed.max, closed.t, replayed.max, replayed.t);
  EXPECT_LE(closed.max, kTolerance) << "at t = " << closed.t << " s";
  EXPECT_LE(replayed.max, kTolerance) << "at t = " << replayed.t << " s";
  // the two runs are different computations (the step override took effect)
  EXPECT_GT(closed.max, 0.0);
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, DefaultStep, testing::Values("case1", "case2"));

TEST(CommandReplay, ReproducesTheRecordedRunExactly) {
  const Scenario sc = load_scenario("case1", {"duration=5"});
  std::unique_ptr<Controller> controller = make_controller(sc);
  CommandRecorder recorder(*controller);
  const RunLog recorded = run_scenario(sc, recorder);
  ASSERT_EQ(static_cast<int>(recorder.commands().size()), recorded.rows());
  CommandReplay replay(recorder.commands());
  const RunLog replayed = run_scenario(sc, replay);
  ASSERT_EQ(replayed.rows(), recorded.rows());
  for (int r = 0; r < recorded.rows(); ++r) {
    for (int c = 0; c < recorded.columns(); ++c) {
      const double a = recorded(r, c), b = replayed(r, c);
      ASSERT_TRUE(a == b || (std::isnan(a) && std::isnan(b)))
          << recorded.names()[c] << " row " << r;
    }
  }
  // a tick beyond the recording is an error, not a silent hold
  CommandReplay short_replay({recorder.commands().front()});
  EXPECT_THROW(run_scenario(sc, short_replay), std::out_of_range);
}

}  // namespace
}  // namespace uvms
