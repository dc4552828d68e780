// The integration-step study of a scenario (issue 5): for each step h, the largest end-tip
// difference between a run at h and a run at h/10, closed loop over the whole run and up to
// the first dead-band split, and with the commands of the h/10 run replayed open loop; the
// process speed at h; the closed loop's own floor; and how far the closed loop carries a
// disturbance far below any of these differences (uvms/scenario/step_study.hpp says why).
// Run: build/bench/uvms_step_study [SCENARIO] [--steps 0.001,0.002,…] (see bench/README.md).
#include "uvms/scenario/step_study.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "uvms/model/error.hpp"

int main(int argc, char** argv) {
  CLI::App cli{"Integration-step study: end-tip differences against a 10x finer step"};
  std::string scenario_name = "case1";
  std::vector<double> steps = {0.001, 0.0025, 0.005, 0.00625, 0.01};
  std::vector<std::string> overrides;
  double roll_deg = 1e-5;
  cli.add_option("SCENARIO", scenario_name, "Scenario file or built-in name")
      ->capture_default_str();
  cli.add_option("--steps", steps, "Steps h to study, s (each must divide the controller period)")
      ->delimiter(',')
      ->capture_default_str();
  cli.add_option("--set", overrides, "Override a scenario value, KEY=VALUE (e.g. integrator=rk6)");
  cli.add_option("--roll", roll_deg, "Initial roll disturbance of the sensitivity run, degrees")
      ->capture_default_str();
  CLI11_PARSE(cli, argc, argv);

  try {
    const uvms::Scenario sc = uvms::load_scenario(scenario_name, overrides);
    const double T = sc.controller.period;
    std::printf("scenario %s, %.0f s, controller period %.3f s, default step %g s, %s\n",
                sc.name.c_str(), sc.duration, T, sc.step,
                std::string(uvms::integrator_name(sc.integrator)).c_str());
    std::printf("largest end-tip difference from a run at h/10, m:\n");
    std::printf("%10s %12s %12s %12s %12s %10s %11s\n", "h (s)", "closed loop", "split at (s)",
                "before it", "replayed", "run (s)", "x real time");
    std::sort(steps.begin(), steps.end());
    for (const double h : steps) {
      const uvms::StepComparison c =
          uvms::compare_steps(uvms::scenario_with_step(scenario_name, overrides, h),
                              uvms::scenario_with_step(scenario_name, overrides, h / 10.0));
      char split[32] = "none";
      if (c.split_tick >= 0) std::snprintf(split, sizeof split, "%.2f", c.split_tick * T);
      std::printf("%10g %12.2e %12s %12.2e %12.2e %10.4f %11.0f\n", h, c.closed_loop.max, split,
                  c.before_split.max, c.replayed.max, c.seconds, sc.duration / c.seconds);
      std::fflush(stdout);
    }
    // the closed loop's own floor: two runs too fine for their integration errors to matter
    const double h_floor = steps.front() / 10.0;
    const uvms::StepComparison floor =
        uvms::compare_steps(uvms::scenario_with_step(scenario_name, overrides, h_floor),
                            uvms::scenario_with_step(scenario_name, overrides, h_floor / 2.0));
    std::printf("closed-loop floor: h = %g s against h = %g s differ by %.2e m\n", h_floor,
                h_floor / 2.0, floor.closed_loop.max);
    // the closed loop's sensitivity at the default step
    const uvms::Sensitivity s = uvms::roll_sensitivity(sc, roll_deg * std::numbers::pi / 180.0);
    char split[48] = "no dead-band split";
    if (s.split_tick >= 0) {
      std::snprintf(split, sizeof split, "dead-band split at t = %.2f s", s.split_tick * T);
    }
    std::printf(
        "sensitivity: an initial roll of %g deg moves the tips by %.2e m at t = 0 and by up to "
        "%.2e m (t = %.2f s; %s)\n",
        roll_deg, s.initial.max, s.run.max, s.run.t, split);
  } catch (const uvms::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
