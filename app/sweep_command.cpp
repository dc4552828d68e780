// `uvms sweep CAMPAIGN [--jobs N | --dask ADDRESS [--chunk N]] [--out DIR]
// [--keep-logs none|all|worst:K] [--quiet]`: runs a campaign (docs/campaign_format.md) on N
// threads into DIR (runs.csv, campaign.json, logs/), resuming what DIR holds. A progress line on
// a terminal: runs done, the pass rate so far and the time left. Exit code 0 when every run is in
// runs.csv, 128 + N when SIGINT or SIGTERM stopped it (the finished rows kept; run it again to go
// on), 2 for a bad campaign file. With --dask, the campaign file is checked here and then handed
// to the Python package (python -m uvms.campaign), whose client sends the runs to the Dask
// scheduler at ADDRESS: the same folder, the same exit codes.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "process.hpp"
#include "stop_signals.hpp"
#include "uvms/campaign/campaign.hpp"
#include "uvms/campaign/sweep.hpp"
#include "uvms/model/error.hpp"

namespace uvms::app {
namespace {

struct SweepArgs {
  std::string campaign;
  std::string out;
  int jobs = 0;
  std::string keep_logs = "none";
  bool quiet = false;
  std::string dask;  // a scheduler's address
  int chunk = 0;     // runs per Dask task; 0: the package's default
};

constexpr const char* kDaskImport = "import uvms.campaign, distributed";

// replaces this process with `python -m uvms.campaign ...` for a Dask scheduler
[[noreturn]] void sweep_on_dask(const SweepArgs& args) {
  std::string tried;
  const std::string python = find_python({"python3"}, kDaskImport, tried);
  if (python.empty()) {
    throw std::runtime_error(
        "uvms sweep --dask needs a Python with the package uvms and Dask's distributed "
        "(`pip install '.[dask]'`, docs/python.md); set UVMS_PYTHON to it (tried " +
        tried + ")");
  }
  std::vector<std::string> argv = {python,   "-m",      "uvms.campaign", args.campaign,
                                   "--dask", args.dask, "--keep-logs",   args.keep_logs};
  if (!args.out.empty()) argv.insert(argv.end(), {"--out", args.out});
  if (args.chunk > 0) argv.insert(argv.end(), {"--chunk", std::to_string(args.chunk)});
  if (args.quiet) argv.emplace_back("--quiet");
  std::cout.flush();
  exec_process(argv);
}

SweepOptions::KeepLogs keep_mode(const std::string& text, int& worst) {
  if (text == "none") return SweepOptions::KeepLogs::kNone;
  if (text == "all") return SweepOptions::KeepLogs::kAll;
  if (text.rfind("worst:", 0) == 0) {
    const std::string n = text.substr(6);
    if (!n.empty() && n.size() <= 6 && n.find_first_not_of("0123456789") == std::string::npos) {
      worst = std::stoi(n);
      if (worst > 0) return SweepOptions::KeepLogs::kWorst;
    }
  }
  throw InputError("--keep-logs", 0, "", "expected none, all or worst:K with K ≥ 1");
}

void sweep(const SweepArgs& args) {
  SweepOptions opt;
  opt.keep_logs = keep_mode(args.keep_logs, opt.keep_worst);
  if (args.jobs < 0) throw InputError("--jobs", 0, "", "must be >= 0 (0: every core)");
  if (args.chunk < 0) throw InputError("--chunk", 0, "", "must be >= 1");
  if (args.dask.empty() && args.chunk > 0) {
    throw InputError("--chunk", 0, "", "is the runs per Dask task: give it with --dask");
  }
  if (!args.dask.empty() && args.jobs > 0) {
    throw InputError("--jobs", 0, "",
                     "is this machine's threads; with --dask the cluster's workers run the runs "
                     "(--chunk sets the runs per task)");
  }
  const Campaign campaign = load_campaign(args.campaign);
  if (!args.dask.empty()) sweep_on_dask(args);
  opt.out = args.out.empty() ? "runs/" + campaign.name : args.out;
  opt.jobs = args.jobs;
  opt.stop = &g_stop;
  const bool show = !args.quiet && isatty(fileno(stderr));
  if (!args.quiet) {
    std::cerr << "uvms sweep: " << campaign.name << " (" << campaign.source << "), "
              << campaign.runs() << " runs of " << campaign.scenario << " into " << opt.out << "\n";
  }
  if (show) {
    opt.progress = [](const SweepProgress& p) {
      const double left = p.done_now > 0 ? p.seconds / static_cast<double>(p.done_now) *
                                               static_cast<double>(p.total - p.done)
                                         : 0.0;
      std::fprintf(stderr, "\r  %ld / %ld runs, %.1f %% passed every band, %.0f s left   ", p.done,
                   p.total, 100.0 * static_cast<double>(p.passed) / static_cast<double>(p.done),
                   left);
    };
  }
  const StopSignals signals;
  const SweepResult r = run_sweep(campaign, opt);
  if (show) std::fprintf(stderr, "\n");
  std::cout << campaign.name << ": " << r.done_before + r.done_now << " of " << r.total
            << " runs in " << r.runs_csv << " (" << r.done_now << " run now, " << r.done_before
            << " before); statistics in " << r.campaign_json << "\n";
  if (!r.complete) {
    std::cerr << "uvms sweep: stopped by signal " << g_signal.load() << " after " << r.done_now
              << " runs; run the same command again to go on\n";
    throw ExitCode{128 + (g_signal.load() > 0 ? g_signal.load() : 2)};
  }
}

}  // namespace

void add_sweep(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("sweep", "Run a campaign of scenario runs over seeds and factors");
  auto args = std::make_shared<SweepArgs>();
  cmd->add_option("CAMPAIGN", args->campaign, "Campaign file (YAML)")->required();
  cmd->add_option("--out", args->out, "Output directory (default: runs/<campaign name>)");
  cmd->add_option("--jobs", args->jobs, "Threads (default 0: every core)");
  cmd->add_option("--keep-logs", args->keep_logs,
                  "Runs whose log.csv is kept: none, all or worst:K (default none)");
  cmd->add_option("--dask", args->dask,
                  "A Dask scheduler's address (tcp://host:8786): the runs go to its workers, "
                  "through the Python package uvms (docs/campaign_format.md)");
  cmd->add_option("--chunk", args->chunk,
                  "Runs per Dask task (default: about eight tasks per worker, at most 100 runs)");
  cmd->add_flag("--quiet", args->quiet, "No progress on standard error");
  cmd->callback([args]() { sweep(*args); });
}

}  // namespace uvms::app
