#pragma once
/// \file
/// One run of a campaign (docs/campaign_format.md), as runs.csv holds it: the scenario with the
/// sample's overrides, run and summarised into one row. A run is a function of the campaign and
/// its index alone, so that any thread, process or machine gives the same row.

#include <string>
#include <vector>

#include "uvms/campaign/campaign.hpp"

namespace uvms {

struct CampaignRun {
  long index = 0;
  /// runs.csv's columns (the same for every run of a campaign): index, the factors' keys,
  /// seed, outcome, diverged, passed, t_stop_s, per band check its largest value and pass_,
  /// per error metric its largest, late largest and RMS per axis
  std::vector<std::string> columns;
  std::string row;      ///< the run's line of runs.csv, its newline included
  bool passed = false;  ///< the run completed and met every band judged in it (runs.csv)
  /// With keep_log: the run's log.csv and summary.json (with the scenario's settings).
  std::string log_csv, summary_json;
  bool completed = true;  ///< the run reached its duration
};

/// Runs sample `index` of the campaign (0 ≤ index < runs()). Throws what load_scenario and
/// run_scenario throw (a controller's error, a diverging state, are outcomes in the row, not
/// exceptions).
CampaignRun run_campaign_index(const Campaign& campaign, long index, bool keep_log = false);

}  // namespace uvms
