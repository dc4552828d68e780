// The integration-step study of a scenario (issue 5): for each step h, the largest end-tip
// difference between a run at h and a run at h/10, closed loop and with the commands of the
// h/10 run replayed open loop; the process speed at h; and the closed loop's own floor.
// Run: build/bench/uvms_step_study [SCENARIO] [--steps 0.001,0.002,…] (see bench/README.md).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "uvms/control/command_replay.hpp"
#include "uvms/model/error.hpp"
#include "uvms/scenario/runner.hpp"
#include "uvms/scenario/scenario.hpp"

namespace {

using uvms::RunLog;
using uvms::Scenario;

// the largest distance between the true end-tips of two logs of the same ticks, m
double max_tip_difference(const RunLog& a, const RunLog& b) {
  double worst = 0.0;
  const int rows = std::min(a.rows(), b.rows());
  for (int r = 0; r < rows; ++r) {
    for (const int c : a.layout().tip) {
      double d2 = 0.0;
      for (int i = 0; i < 3; ++i) d2 += std::pow(a(r, c + i) - b(r, c + i), 2);
      worst = std::max(worst, std::sqrt(d2));
    }
  }
  return worst;
}

// the scenario at step h (validated: h must divide the controller period)
Scenario with_step(const std::string& name, std::vector<std::string> overrides, double h) {
  char step[64];
  std::snprintf(step, sizeof step, "step=%.17g", h);
  overrides.push_back(step);
  return uvms::load_scenario(name, overrides);
}

// a closed-loop run at the scenario's step, with its commands, and its CPU time
struct ClosedLoop {
  RunLog log;
  std::vector<uvms::ControlCommand> commands;
  double seconds;
};

ClosedLoop closed_loop(const Scenario& sc) {
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<uvms::Controller> controller = uvms::make_controller(sc);
  uvms::CommandRecorder recorder(*controller);
  RunLog log = uvms::run_scenario(sc, recorder);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {std::move(log), recorder.commands(), s};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Integration-step study: end-tip differences against a 10x finer step"};
  std::string scenario_name = "case1";
  std::vector<double> steps = {0.0005, 0.001, 0.002, 0.0025, 0.005, 0.01};
  std::vector<std::string> overrides;
  cli.add_option("SCENARIO", scenario_name, "Scenario file or built-in name")
      ->capture_default_str();
  cli.add_option("--steps", steps, "Steps h to study, s (each must divide the controller period)")
      ->delimiter(',')
      ->capture_default_str();
  cli.add_option("--set", overrides, "Override a scenario value, KEY=VALUE");
  CLI11_PARSE(cli, argc, argv);

  try {
    const Scenario sc = uvms::load_scenario(scenario_name, overrides);
    std::printf("scenario %s, %.0f s, controller period %.3f s, default step %g s\n",
                sc.name.c_str(), sc.duration, sc.controller.period, sc.step);
    std::printf("largest end-tip difference from a run at h/10, m:\n");
    std::printf("%10s %14s %14s %12s %12s\n", "h (s)", "closed loop", "replayed", "run (s)",
                "x real time");
    std::sort(steps.begin(), steps.end());
    for (const double h : steps) {
      const ClosedLoop coarse = closed_loop(with_step(scenario_name, overrides, h));
      const ClosedLoop fine = closed_loop(with_step(scenario_name, overrides, h / 10.0));
      uvms::CommandReplay replay(fine.commands);
      const RunLog replayed = uvms::run_scenario(with_step(scenario_name, overrides, h), replay);
      std::printf("%10g %14.2e %14.2e %12.4f %12.0f\n", h, max_tip_difference(coarse.log, fine.log),
                  max_tip_difference(replayed, fine.log), coarse.seconds,
                  sc.duration / coarse.seconds);
      std::fflush(stdout);
    }
    // the closed loop's own floor: two runs too fine for their integration errors to matter
    const double h_floor = steps.front() / 10.0;
    const ClosedLoop a = closed_loop(with_step(scenario_name, overrides, h_floor));
    const ClosedLoop b = closed_loop(with_step(scenario_name, overrides, h_floor / 2.0));
    std::printf("closed-loop floor: h = %g s against h = %g s differ by %.2e m\n", h_floor,
                h_floor / 2.0, max_tip_difference(a.log, b.log));
  } catch (const uvms::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
