// The computation delay (controller.delay): the command computed from the sample at kT acts from
// kT + delay. A delay of m whole periods plus d gives the plant the trajectory of a delay d with
// every command replayed m ticks late (the plant's zero command before the first), so that a
// delay of several periods is as many commands in flight, in order, none lost or repeated.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "uvms/control/command_replay.hpp"
#include "uvms/scenario/runner.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms {
namespace {

// the log's columns of the plant's true state: vehicle pose and error, joint angles, end-tips
std::vector<int> state_columns(const RunLog& log) {
  std::vector<int> out;
  for (int c = 0; c < log.columns(); ++c) {
    const std::string& n = log.names()[static_cast<std::size_t>(c)];
    if (n.rfind("base_", 0) == 0 || n.rfind("q_", 0) == 0 || n.rfind("tip", 0) == 0) {
      out.push_back(c);
    }
  }
  return out;
}

// the largest difference between two runs' true states, over every tick
double max_difference(const RunLog& a, const RunLog& b) {
  EXPECT_EQ(a.rows(), b.rows());
  double d = 0.0;
  for (int r = 0; r < std::min(a.rows(), b.rows()); ++r) {
    for (int c : state_columns(a)) d = std::max(d, std::abs(a(r, c) - b(r, c)));
  }
  return d;
}

std::string delay(double seconds) { return "controller.delay=" + std::to_string(seconds); }

TEST(ComputationDelay, SeveralPeriodsAreTheCommandsReplayedThatManyTicksLate) {
  const Scenario closed = load_scenario("case1", {"duration=4"});
  std::unique_ptr<Controller> rac = make_controller(closed);
  CommandRecorder recorder(*rac);
  run_scenario(closed, recorder);
  const std::vector<ControlCommand>& c = recorder.commands();
  const double T = closed.controller.period;
  const ControlCommand zero(closed.model.njoints(),
                            static_cast<int>(closed.model.thrusters.size()));
  for (const double d : {0.0, T / 4}) {
    for (const int m : {1, 2, 3}) {
      CommandReplay replay(c);
      const RunLog late =
          run_scenario(load_scenario("case1", {"duration=4", delay(m * T + d)}), replay);
      std::vector<ControlCommand> shifted(static_cast<std::size_t>(m), zero);
      shifted.insert(shifted.end(), c.begin(), c.end() - m);
      CommandReplay shifted_replay(shifted);
      const RunLog reference =
          run_scenario(load_scenario("case1", {"duration=4", delay(d)}), shifted_replay);
      ASSERT_TRUE(late.status().completed()) << late.status().message;
      EXPECT_EQ(max_difference(late, reference), 0.0) << "delay " << m << " T + " << d << " s";
      // and it is a delay: not the run one period less late
      CommandReplay again(c);
      const RunLog earlier =
          run_scenario(load_scenario("case1", {"duration=4", delay((m - 1) * T + d)}), again);
      EXPECT_GT(max_difference(late, earlier), 1e-6) << "delay " << m << " T + " << d << " s";
    }
  }
}

}  // namespace
}  // namespace uvms
