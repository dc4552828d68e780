// The integration-step study: a step against a tenth of it, closed loop and replayed.
#include "uvms/scenario/step_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "uvms/control/command_replay.hpp"
#include "uvms/scenario/runner.hpp"

namespace uvms {
namespace {

// which side of the dead band a voltage is on: inside it (0 V), or beyond one of its edges; a
// voltage only changes side by a jump, since the inverse curve skips the band
int side(double v) { return (v > 0.0) - (v < 0.0); }

}  // namespace

TipDifference tip_difference(const RunLog& a, const RunLog& b, int rows) {
  const int n = rows < 0 ? std::min(a.rows(), b.rows()) : std::min({rows, a.rows(), b.rows()});
  TipDifference d;
  for (int r = 0; r < n; ++r) {
    for (const int c : a.layout().tip) {
      double e2 = 0.0;
      for (int i = 0; i < 3; ++i) e2 += std::pow(a(r, c + i) - b(r, c + i), 2);
      if (std::sqrt(e2) > d.max) d = {std::sqrt(e2), a(r, a.layout().t)};
    }
  }
  return d;
}

int first_dead_band_split(const std::vector<ControlCommand>& a,
                          const std::vector<ControlCommand>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::VectorXd &va = a[k].voltages, &vb = b[k].voltages;
    for (Eigen::Index i = 0; i < std::min(va.size(), vb.size()); ++i) {
      if (side(va[i]) != side(vb[i])) return static_cast<int>(k);
    }
  }
  return -1;
}

RecordedRun run_recorded(const Scenario& scenario) {
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<Controller> controller = make_controller(scenario);
  CommandRecorder recorder(*controller);
  RunLog log = run_scenario(scenario, recorder);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {std::move(log), recorder.commands(), s};
}

StepComparison compare_steps(const Scenario& coarse, const Scenario& fine) {
  const RecordedRun c = run_recorded(coarse);
  const RecordedRun f = run_recorded(fine);
  StepComparison out;
  out.h = coarse.step;
  out.seconds = c.seconds;
  out.closed_loop = tip_difference(c.log, f.log);
  out.split_tick = first_dead_band_split(c.commands, f.commands);
  // the split's command acts after its tick: that tick's row still compares like with like
  out.before_split = tip_difference(c.log, f.log, out.split_tick < 0 ? -1 : out.split_tick + 1);
  CommandReplay replay(f.commands);
  out.replayed = tip_difference(run_scenario(coarse, replay), f.log);
  return out;
}

Sensitivity roll_sensitivity(const Scenario& scenario, double roll) {
  Scenario turned = scenario;
  turned.base_rpy[0] += roll;
  const RecordedRun a = run_recorded(scenario), b = run_recorded(turned);
  Sensitivity s;
  s.initial = tip_difference(a.log, b.log, 1);
  s.run = tip_difference(a.log, b.log);
  s.split_tick = first_dead_band_split(a.commands, b.commands);
  return s;
}

Scenario scenario_with_step(const std::string& name, std::vector<std::string> overrides, double h) {
  char step[64];
  std::snprintf(step, sizeof step, "step=%.17g", h);
  overrides.emplace_back(step);
  return load_scenario(name, overrides);
}

}  // namespace uvms
