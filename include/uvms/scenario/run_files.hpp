#pragma once
/// \file
/// The files of one run in its output folder, never lost or mismatched: log.csv and summary.json
/// are written under temporary names (`.log.csv.<pid>.tmp`, `.summary.json.<pid>.tmp`) and
/// renamed into place, log first, only when the run has completed. A run that stopped early
/// (a non-finite state, SIGINT or SIGTERM) is kept as `log.partial.csv` and
/// `summary.partial.json`, whose status says why and when; a run that failed (an exception, a
/// full disk) leaves nothing. Either way the previous run's log.csv and summary.json in the
/// folder stay as they were.

#include <string>

namespace uvms {

class RunFiles {
 public:
  /// Creates `dir` (and its parents) if needed; throws std::runtime_error naming it if it
  /// cannot, or if it is not a folder.
  explicit RunFiles(std::string dir);
  RunFiles(const RunFiles&) = delete;
  RunFiles& operator=(const RunFiles&) = delete;
  /// Removes the temporary files unless commit() or keep_partial() ran.
  ~RunFiles();

  const std::string& dir() const { return dir_; }
  /// Where the log is written while the run goes on.
  const std::string& log_temp() const { return log_temp_; }
  /// The names the files end under.
  std::string log_path(bool partial) const;
  std::string summary_path(bool partial) const;

  /// Writes `summary_json` to its temporary name, then renames both files into place as
  /// log.csv and summary.json (`partial` false) or log.partial.csv and summary.partial.json.
  /// Throws std::runtime_error naming the file on any error, leaving the previous files.
  void commit(const std::string& summary_json, bool partial = false);

 private:
  std::string dir_, log_temp_, summary_temp_;
  bool done_ = false;
};

}  // namespace uvms
