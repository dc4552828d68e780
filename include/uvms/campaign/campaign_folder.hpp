#pragma once
/// \file
/// A campaign's folder (docs/campaign_format.md): plan.json (which campaign its rows belong to),
/// runs.csv (one row per finished run, appended one write per row so that a row is on disk
/// whole or not at all, sorted by index at the end), campaign.json (the statistics) and logs/.
/// Whoever runs the runs (threads in this process, the workers of a Dask cluster) hands each
/// finished run to append(); the folder knows which runs are still to do, so that a second
/// sweep into it resumes without running an index twice or losing one.

#include <string>
#include <vector>

#include "uvms/campaign/campaign.hpp"
#include "uvms/campaign/campaign_run.hpp"
#include "uvms/campaign/statistics.hpp"

namespace uvms {

class CampaignFolder {
 public:
  /// Creates `dir` if needed and writes plan.json, or checks that the plan.json there is this
  /// campaign's (InputError naming the folder otherwise); reads the whole rows of runs.csv (a
  /// last line cut short, by a kill or a full disk, is cut off the file). Throws
  /// std::runtime_error naming the folder if it cannot be created or written.
  CampaignFolder(const Campaign& campaign, const std::string& dir);
  ~CampaignFolder();
  CampaignFolder(const CampaignFolder&) = delete;
  CampaignFolder& operator=(const CampaignFolder&) = delete;

  /// The indices runs.csv does not hold, ascending.
  std::vector<long> todo() const;
  long total() const { return campaign_.runs(); }
  long done() const { return static_cast<long>(table_.rows.size()); }
  /// Of the done runs, those that met every stated band.
  long passed() const { return passed_; }

  /// Appends a finished run's row (one write), and its log.csv and summary.json into
  /// logs/run_<index>/ if the run carries them. Throws InputError if its columns are not those
  /// of the rows already there (another scenario), std::runtime_error naming the file for a
  /// write that fails (the rows before it stay whole). One caller at a time.
  void append(const CampaignRun& run);

  /// Rewrites runs.csv sorted by index and writes campaign.json (worst runs: max(5,
  /// keep_worst)); with keep_worst > 0 and every run done, runs the keep_worst worst runs again
  /// and keeps their logs. Returns whether every run is done.
  bool finish(int keep_worst = 0);

  const std::string& dir() const { return dir_; }
  std::string runs_csv() const;
  std::string campaign_json() const;

 private:
  const Campaign& campaign_;
  std::string dir_;
  RunsTable table_;
  std::string header_;  // runs.csv's first line, as written ("" before the first row)
  long passed_ = 0;
  int fd_ = -1;  // runs.csv, opened for appending at the first row
};

}  // namespace uvms
