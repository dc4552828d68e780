#pragma once
/// \file
/// The integration-step study (issue 5; bench/README.md, "Step study"): a scenario at a step h
/// against the same scenario at h/10, end-tips compared at the controller ticks.
///
/// Three comparisons, because the closed loop is not a continuous function of its data. The
/// thrusters' dead band (design §2) rounds a demanded thrust inside the band to zero or to the
/// band's edge: a demand near the rounding point goes one way or the other on a difference far
/// below any integration error, and the two runs then part by the effect of a whole period's
/// 0.08-0.27 N. So:
/// - `closed_loop`: the two closed-loop runs over the whole run;
/// - `before_split`: the same up to the first tick at which their commands leave a thruster on
///   different sides of its dead band (the whole run if they never do);
/// - `replayed`: the fine run's commands replayed open loop at h against the fine run itself,
///   the integrator's error alone, with no dead-band decision to take.

#include <string>
#include <vector>

#include "uvms/control/controller.hpp"
#include "uvms/scenario/run_log.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms {

/// The largest distance between the end-tips of two logs of the same ticks, and its time.
struct TipDifference {
  double max = 0.0;  ///< m, over the ticks compared and every arm
  double t = 0.0;    ///< s
};

/// Over the first `rows` rows of both logs (every common row if negative).
TipDifference tip_difference(const RunLog& a, const RunLog& b, int rows = -1);

/// The first tick at which two runs' commands put a thruster on different sides of its dead
/// band (0 V in one and beyond an edge in the other, or beyond opposite edges); -1 if there is
/// none.
int first_dead_band_split(const std::vector<ControlCommand>& a,
                          const std::vector<ControlCommand>& b);

/// A closed-loop run of a scenario with the commands its controller gave.
struct RecordedRun {
  RunLog log;
  std::vector<ControlCommand> commands;
  double seconds = 0.0;  ///< wall-clock time of the run (controller construction included)
};
RecordedRun run_recorded(const Scenario& scenario);

/// One row of the study: `coarse` (step h) against `fine` (step h/10, otherwise the same).
struct StepComparison {
  double h = 0.0;              ///< s
  TipDifference closed_loop;   ///< closed loop against closed loop, whole run
  int split_tick = -1;         ///< the first dead-band split between them, -1 if none
  TipDifference before_split;  ///< closed loop, up to and including the split's tick
  TipDifference replayed;      ///< the fine run's commands replayed at h, against the fine run
  double seconds = 0.0;        ///< the coarse closed-loop run's wall-clock time
};
StepComparison compare_steps(const Scenario& coarse, const Scenario& fine);

/// How far the closed loop carries a small disturbance: the run with the vehicle's initial roll
/// turned by `roll` (rad) against the run as given, at the scenario's own step.
struct Sensitivity {
  TipDifference initial;  ///< the tips' displacement at t = 0
  TipDifference run;      ///< the largest over the run
  int split_tick = -1;    ///< the first dead-band split between the two runs
};
Sensitivity roll_sensitivity(const Scenario& scenario, double roll);

/// The scenario (a file or built-in name) with `overrides` and its step set to h.
Scenario scenario_with_step(const std::string& name, std::vector<std::string> overrides, double h);

}  // namespace uvms
