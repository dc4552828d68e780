// `uvms run [SCENARIO] [--out DIR] [--set KEY=VALUE]...` (design §8): runs a scenario, writes
// DIR/log.csv and DIR/summary.json, and prints the metrics beside the paper's bands. A missed
// band is a result, not an error: the exit code is 0 unless the scenario is invalid (2), the run
// stopped at a non-finite state (3) or it was interrupted (128 + the signal). The files are
// renamed into place only when the run completed (uvms/scenario/run_files.hpp).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "stop_signals.hpp"
#include "uvms/scenario/csv_stream.hpp"
#include "uvms/scenario/run_files.hpp"
#include "uvms/scenario/runner.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms::app {
namespace {

struct RunOptions {
  std::string scenario = "case1";
  std::string out;
  std::vector<std::string> overrides;
  bool quiet = false;
};

void run(const RunOptions& opt) {
  const Scenario sc = load_scenario(opt.scenario, opt.overrides);
  RunFiles files(opt.out.empty() ? "runs/" + sc.name : opt.out);

  // warnings even with --quiet: they ask for a change to the input
  for (const std::string& w : sc.warnings) std::cerr << "uvms run: warning: " << w << "\n";
  if (!opt.quiet) {
    std::cerr << "uvms run: " << sc.name << " (" << sc.source << "), controller "
              << ControllerSettings::kTypeNames[static_cast<int>(sc.controller.type)] << ", "
              << sc.duration << " s\n";
  }
  // progress on a terminal only: a line rewritten in place
  const bool show_progress = !opt.quiet && isatty(fileno(stderr));
  const auto start = std::chrono::steady_clock::now();
  // log.csv is written while the run goes on, by a thread of its own, under a temporary name;
  // the log keeps only its last row, so that memory stays flat however long the run
  std::unique_ptr<CsvStream> csv;
  const StopSignals signals;
  const RunLog log = run_scenario(
      sc,
      [&](double t) {
        if (show_progress) std::fprintf(stderr, "\r  t = %5.1f / %.1f s", t, sc.duration);
      },
      [&](const RunLog& l, int row) {
        if (!csv) csv = std::make_unique<CsvStream>(files.log_temp(), l.names());
        csv->push(l.row(row));
      },
      RunLog::Rows::kLast, &g_stop);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const RunStatus& status = log.status();
  if (show_progress) std::fprintf(stderr, "\r  t = %5.1f / %.1f s\n", status.t_stop, sc.duration);

  if (!csv) csv = std::make_unique<CsvStream>(files.log_temp(), log.names());  // no rows
  csv->finish();
  const RunSummary summary = log.summarize(sc.bands, scenario_to_json(sc));
  const bool partial = !status.completed();
  files.commit(summary.json(), partial);

  std::cout << sc.name << ": "
            << (sc.controller.type == ControllerSettings::Type::kRac
                    ? "resolved acceleration control"
                    : "kinematic baseline")
            << (opt.overrides.empty() ? "" : " with overrides");
  for (const std::string& o : opt.overrides) std::cout << " " << o;
  std::cout << "\n";
  summary.print_table(std::cout);
  std::printf("wrote %s (%d rows) and %s; %.3f s of computing, %.0fx real time\n",
              files.log_path(partial).c_str(), log.rows(), files.summary_path(partial).c_str(),
              wall, status.t_stop / wall);
  std::fflush(stdout);
  if (status.outcome == RunStatus::Outcome::kInterrupted) {
    std::cerr << "uvms run: " << status.message << " by signal " << g_signal.load()
              << "; the partial run is in " << files.log_path(true) << "\n";
    throw ExitCode{128 + g_signal.load()};
  }
  if (status.outcome == RunStatus::Outcome::kNonFinite ||
      status.outcome == RunStatus::Outcome::kControllerError) {
    std::cerr << "uvms run: error: the run stopped at t = " << status.t_stop
              << " s: " << status.message << "; the run up to then is in " << files.log_path(true)
              << "\n";
    throw ExitCode{status.outcome == RunStatus::Outcome::kNonFinite ? kExitNonFinite
                                                                    : kExitFailure};
  }
}

}  // namespace

void add_run(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "run", "Run a scenario (file or built-in case1, case2); write log.csv and summary.json");
  auto opt = std::make_shared<RunOptions>();
  cmd->add_option("SCENARIO", opt->scenario, "Scenario file (YAML) or built-in name")
      ->capture_default_str();
  cmd->add_option("--out", opt->out, "Output directory (default: runs/<scenario name>)");
  cmd->add_option("--set", opt->overrides,
                  "Override a scenario value, KEY=VALUE (e.g. controller.rac.wdot_term=false)")
      ->expected(1)
      ->take_all();
  cmd->add_flag("--quiet", opt->quiet, "No progress on standard error");
  cmd->callback([opt]() { run(*opt); });
}

}  // namespace uvms::app
