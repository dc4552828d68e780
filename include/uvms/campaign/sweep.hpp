#pragma once
/// \file
/// Running a campaign (docs/campaign_format.md) in-process: every run not yet in the folder
/// (uvms/campaign/campaign_folder.hpp) on a pool of threads, each run with its own scenario,
/// plant and controller, each finished run appended to the folder. Results do not depend on the
/// number of threads or the order in which runs finish.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "uvms/campaign/campaign.hpp"
#include "uvms/campaign/campaign_folder.hpp"

namespace uvms {

/// How far a sweep is, for a progress report.
struct SweepProgress {
  long done = 0;         ///< runs finished, this sweep and before
  long total = 0;        ///< runs of the campaign
  long passed = 0;       ///< of the done ones, those that met every stated band
  double seconds = 0.0;  ///< since this sweep started
  long done_now = 0;     ///< runs finished by this sweep
};

struct SweepOptions {
  std::string out;  ///< the folder (created)
  int jobs = 0;     ///< threads; 0: every core
  /// Which runs keep their log.csv and summary.json (DIR/logs/run_<index>/): none, the worst
  /// `keep_worst` (run again at the end: a run is a function of its index), or all.
  enum class KeepLogs { kNone, kWorst, kAll };
  KeepLogs keep_logs = KeepLogs::kNone;
  int keep_worst = 5;
  /// Once true, no run starts; the runs in flight finish and are written.
  const std::atomic<bool>* stop = nullptr;
  /// Called after each run (from one thread at a time).
  std::function<void(const SweepProgress&)> progress;
};

struct SweepResult {
  long total = 0;                       ///< runs of the campaign
  long done_before = 0;                 ///< found in runs.csv at the start
  long done_now = 0;                    ///< run by this sweep
  bool complete = false;                ///< every run is in runs.csv
  std::string runs_csv, campaign_json;  ///< the files written
};

/// Runs the campaign's runs not yet in options.out/runs.csv. Throws InputError if the folder
/// holds another campaign's runs (a different plan), std::runtime_error naming the file for a
/// write that fails (what was written before stays whole).
SweepResult run_sweep(const Campaign& campaign, const SweepOptions& options);

}  // namespace uvms
