// One run of a campaign into its runs.csv row (uvms/campaign/campaign_run.hpp).
#include "uvms/campaign/campaign_run.hpp"

#include <sstream>

#include "csv.hpp"
#include "uvms/scenario/run_log.hpp"
#include "uvms/scenario/runner.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms {
namespace {

using detail::csv_number;

const char* axis_name(const ErrorMetrics& e, int a) {
  static const char* xyz[] = {"x", "y", "z"};
  static const char* rpy[] = {"roll", "pitch", "yaw"};
  return e.unit == "rad" ? rpy[a] : xyz[a];
}

std::string check_name(const BandCheck& b) { return b.metric + (b.late ? "_late" : ""); }

std::vector<std::string> columns(const Campaign& c, const RunSummary& s) {
  std::vector<std::string> h = {"index"};
  for (const Factor& f : c.factors) h.push_back(f.key);
  for (const char* name : {"seed", "outcome", "diverged", "passed", "t_stop_s"}) h.push_back(name);
  for (const BandCheck& b : s.checks) {
    h.push_back(check_name(b) + "_max");
    h.push_back("pass_" + check_name(b));
  }
  for (const ErrorMetrics& e : s.errors) {
    for (int a = 0; a < 3; ++a) h.push_back(e.key + "_max_" + axis_name(e, a));
    for (int a = 0; a < 3; ++a) h.push_back(e.key + "_max_late_" + axis_name(e, a));
    for (int a = 0; a < 3; ++a) h.push_back(e.key + "_rms_" + axis_name(e, a));
  }
  return h;
}

// whether a stated band is judged in a run: its window has rows, or the run stopped before the
// end of a scenario whose late window it would have reached (`late_possible`), failing it
bool judged(const BandCheck& b, bool diverged, bool late_possible) {
  return b.status == BandCheck::Status::kPass || b.status == BandCheck::Status::kFail ||
         (diverged && b.status == BandCheck::Status::kNoData && (!b.late || late_possible));
}

// runs.csv's `passed`: the run completed and met every band judged in it (a run shorter than the
// late window's start is judged on the other bands)
bool passed(const RunSummary& s, bool late_possible) {
  if (!s.status.completed()) return false;
  for (const BandCheck& b : s.checks) {
    if (judged(b, false, late_possible) && b.status != BandCheck::Status::kPass) return false;
  }
  return true;
}

// `late_possible`: the scenario runs past the late window's start (so that a run which stopped
// before it has failed its late bands too)
std::vector<std::string> fields(const Sample& sample, const RunSummary& s, bool late_possible) {
  std::vector<std::string> f = {std::to_string(sample.index)};
  for (const std::string& v : sample.values) f.push_back(v);
  const bool diverged = s.status.outcome == RunStatus::Outcome::kNonFinite;
  f.push_back(std::to_string(sample.seed));
  f.push_back(outcome_name(s.status.outcome));
  f.push_back(diverged ? "1" : "0");
  f.push_back(passed(s, late_possible) ? "1" : "0");
  f.push_back(csv_number(s.status.t_stop));
  // per band: 1 pass, 0 fail (a diverged run fails every stated band), empty when the band is
  // not stated or its window has no rows (a late window after a short run's end)
  for (const BandCheck& b : s.checks) {
    f.push_back(csv_number(b.value));
    f.push_back(!judged(b, diverged, late_possible)
                    ? ""
                    : (b.status == BandCheck::Status::kPass && !diverged ? "1" : "0"));
  }
  for (const ErrorMetrics& e : s.errors) {
    for (double x : e.max_abs) f.push_back(csv_number(x));
    for (double x : e.max_abs_late) f.push_back(csv_number(x));
    for (double x : e.rms) f.push_back(csv_number(x));
  }
  return f;
}

}  // namespace

CampaignRun run_campaign_index(const Campaign& c, long index, bool keep_log) {
  const Sample s = campaign_sample(c, index);
  const Scenario sc = load_scenario(c.scenario, s.overrides);
  const RunLog log = run_scenario(sc, {}, {}, keep_log ? RunLog::Rows::kAll : RunLog::Rows::kLast);
  const RunSummary summary =
      log.summarize(sc.bands, keep_log ? scenario_to_json(sc) : std::string());
  CampaignRun run;
  run.index = index;
  run.columns = columns(c, summary);
  const bool late_possible = sc.bands.late_after <= sc.duration;
  run.row = detail::csv_line(fields(s, summary, late_possible));
  run.passed = passed(summary, late_possible);
  run.completed = log.status().completed();
  if (keep_log) {
    std::ostringstream csv;
    log.write_csv(csv);
    run.log_csv = csv.str();
    run.summary_json = summary.json();
  }
  return run;
}

}  // namespace uvms
