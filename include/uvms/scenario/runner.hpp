#pragma once
/// \file
/// The sampled-data loop (design §6), written out plainly in one place: physics at the step h
/// between controller ticks at the period T; commands held between ticks (zero-order hold) and
/// applied a computation delay d after their sample; sensors sample at their own rates.

#include <functional>

#include "uvms/scenario/run_log.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms {

/// Called now and then with the simulated time, s (for progress reports).
using ProgressFn = std::function<void(double t)>;

/// Runs the scenario and returns its log: one row per controller tick, with the plant's true
/// state (errors are desired minus true).
RunLog run_scenario(const Scenario& scenario, const ProgressFn& progress = {});

}  // namespace uvms
