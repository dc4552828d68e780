// Convergence in the integration step (issue 5): the built-in cases at their default step h
// against a run at h/10, end-tips compared row by row at the controller ticks, must agree to
// 1e-5 m, with the fine run's commands replayed open loop at h (the integrator's error) and in
// closed loop up to the first dead-band split (uvms/scenario/step_study.hpp says why not
// beyond). (The full study over several steps: build/bench/uvms_step_study, bench/README.md.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "uvms/control/command_replay.hpp"
#include "uvms/scenario/runner.hpp"
#include "uvms/scenario/scenario.hpp"
#include "uvms/scenario/step_study.hpp"

namespace uvms {
namespace {

constexpr double kTolerance = 1e-5;  // m

// both criteria of the step study at one step
void expect_within_tolerance(const char* name, const std::vector<std::string>& overrides,
                             double h) {
  const Scenario coarse = scenario_with_step(name, overrides, h);
  const Scenario fine = scenario_with_step(name, overrides, h / 10.0);
  const StepComparison c = compare_steps(coarse, fine);
  std::printf(
      "[ step    ] %s %s, h = %g s vs %g s: max tip difference %.3g m closed loop (t = %g s), "
      "%.3g m before the first dead-band split (tick %d), %.3g m replayed (t = %g s)\n",
      name, std::string(integrator_name(coarse.integrator)).c_str(), coarse.step, fine.step,
      c.closed_loop.max, c.closed_loop.t, c.before_split.max, c.split_tick, c.replayed.max,
      c.replayed.t);
  // the integrator's error: the fine run's commands replayed at the default step
  EXPECT_LE(c.replayed.max, kTolerance) << "at t = " << c.replayed.t << " s";
  // closed loop, as long as the two runs take the same dead-band decisions
  EXPECT_LE(c.before_split.max, kTolerance) << "at t = " << c.before_split.t << " s";
  // the comparison covers most of the run
  if (c.split_tick >= 0) EXPECT_GT(c.split_tick * coarse.controller.period, coarse.duration / 2);
  // the two runs are different computations (the step override took effect)
  EXPECT_GT(c.closed_loop.max, 0.0);
}

class DefaultStep : public testing::TestWithParam<const char*> {};

TEST_P(DefaultStep, EndTipsMatchATenTimesFinerStep) {
  expect_within_tolerance(GetParam(), {}, load_scenario(GetParam()).step);
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, DefaultStep, testing::Values("case1", "case2"));

// the exponential method at twice RK4's default step (docs/simulation.md): T/4 for case 1, T/10
// for case 2, where RK4 needs T/8 and T/20
TEST(ExponentialStep, Etdrk4AtTwiceTheDefaultStepMatchesATenTimesFinerStep) {
  for (const char* name : {"case1", "case2"}) {
    SCOPED_TRACE(name);
    expect_within_tolerance(name, {"integrator=etdrk4"}, 2.0 * load_scenario(name).step);
  }
}

// the dead-band split: the first tick at which the runs' voltages of a thruster lie on different
// sides of its dead band
TEST(StepStudy, FindsTheFirstDeadBandSplit) {
  ControlCommand a(0, 3), b(0, 3);
  a.voltages << 0.0, 2.0, -1.5;
  b.voltages << 0.0, 2.1, -1.4;  // different voltages, the same sides
  std::vector<ControlCommand> x = {a, a, a}, y = {b, b, b};
  EXPECT_EQ(first_dead_band_split(x, y), -1);
  y[2].voltages[1] = 0.0;
  EXPECT_EQ(first_dead_band_split(x, y), 2);
  x[1].voltages[0] = 1.3;
  EXPECT_EQ(first_dead_band_split(x, y), 1);
  // beyond opposite edges (the dead band's `edge` rounding jumps across it)
  x[0].voltages[2] = 1.25;
  EXPECT_EQ(first_dead_band_split(x, y), 0);
}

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
  // a tick beyond the recording stops the run, not a silent hold
  CommandReplay short_replay({recorder.commands().front()});
  const RunLog cut = run_scenario(sc, short_replay);
  EXPECT_EQ(cut.status().outcome, RunStatus::Outcome::kControllerError);
  EXPECT_NE(cut.status().message.find("no command recorded for tick 1"), std::string::npos)
      << cut.status().message;
  EXPECT_EQ(cut.rows(), 1);
}

}  // namespace
}  // namespace uvms
