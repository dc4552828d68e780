// Campaigns (docs/campaign_format.md): uvms._uvms.Campaign, one run of it (run_campaign_index,
// which a Dask worker calls), the campaign's folder (CampaignFolder, which the client appends
// the workers' rows to) and the in-process sweep on threads (run_sweep). python/uvms/campaign.py
// builds uvms.campaign.run on these.
#include <nanobind/stl/function.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <atomic>
#include <new>
#include <string>
#include <vector>

#include "common.hpp"
#include "uvms/campaign/campaign.hpp"
#include "uvms/campaign/campaign_folder.hpp"
#include "uvms/campaign/campaign_run.hpp"
#include "uvms/campaign/statistics.hpp"
#include "uvms/campaign/sweep.hpp"

namespace uvms::python {
namespace {

using namespace nb::literals;

// the sweep's figures, as uvms.campaign.run returns them (with the files' paths)
nb::dict result_dict(const SweepResult& r) {
  nb::dict d;
  d["total"] = r.total;
  d["done_before"] = r.done_before;
  d["done_now"] = r.done_now;
  d["complete"] = r.complete;
  d["runs_csv"] = r.runs_csv;
  d["campaign_json"] = r.campaign_json;
  return d;
}

// run_sweep with the GIL released; `progress(done, total, passed, seconds, done_now)` with the
// GIL held after each run. Ctrl-C (Python's SIGINT handler sets a flag, looked at after each
// run), or an exception from `progress`, stops it after the runs in flight; the folder is
// written and the exception handed back as the result's "error", for the caller to raise.
nb::dict sweep(const Campaign& c, const std::string& out, int jobs, const std::string& keep_logs,
               int keep_worst, nb::object progress) {
  SweepOptions opt;
  opt.out = out;
  opt.jobs = jobs;
  if (keep_logs == "none") {
    opt.keep_logs = SweepOptions::KeepLogs::kNone;
  } else if (keep_logs == "all") {
    opt.keep_logs = SweepOptions::KeepLogs::kAll;
  } else if (keep_logs == "worst") {
    opt.keep_logs = SweepOptions::KeepLogs::kWorst;
  } else {
    throw nb::value_error("keep_logs must be 'none', 'all' or 'worst'");
  }
  opt.keep_worst = keep_worst;
  std::atomic<bool> stop{false};
  nb::object interrupt;
  opt.stop = &stop;
  opt.progress = [&](const SweepProgress& p) {
    nb::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      interrupt = take_raised_exception();
      stop = true;
    }
    if (!progress.is_none() && !stop) {
      try {
        progress(p.done, p.total, p.passed, p.seconds, p.done_now);
      } catch (nb::python_error& e) {
        interrupt = nb::borrow(e.value());
        stop = true;
      }
    }
  };
  SweepResult r;
  {
    nb::gil_scoped_release release;
    r = run_sweep(c, opt);
  }
  nb::dict d = result_dict(r);
  d["error"] = interrupt.is_valid() ? interrupt : nb::none();
  return d;
}

}  // namespace

void bind_campaign(nb::module_& m) {
  nb::class_<Campaign>(m, "Campaign",
                       "A campaign file, read and checked (docs/campaign_format.md): "
                       "uvms.campaign.load(path)")
      .def_ro("name", &Campaign::name)
      .def_ro("source", &Campaign::source, "the campaign file")
      .def_ro("scenario", &Campaign::scenario, "the base scenario: a built-in name or a path")
      .def_ro("overrides", &Campaign::overrides, "KEY=VALUE given to every run")
      .def_ro("seed", &Campaign::seed, "the campaign's own seed")
      .def_prop_ro("runs", &Campaign::runs, "every run: grid cells × replicates")
      .def_prop_ro("cells", &Campaign::cells, "the grid's cells")
      .def_prop_ro(
          "factors",
          [](const Campaign& c) {
            nb::list out;
            for (const Factor& f : c.factors) {
              nb::dict d;
              d["key"] = f.key;
              d["kind"] = factor_kind_name(f.kind);
              if (f.kind == Factor::Kind::kGrid) {
                d["levels"] = f.levels;
              } else {
                d["bounds"] = nb::make_tuple(f.lo, f.hi);
              }
              out.append(d);
            }
            return out;
          },
          "per factor: key, kind (grid, uniform, normal, log_uniform), levels or bounds")
      .def(
          "sample",
          [](const Campaign& c, long index) {
            if (index < 0 || index >= c.runs()) throw nb::index_error("no such run");
            const Sample s = campaign_sample(c, index);
            nb::dict d;
            d["index"] = s.index;
            d["seed"] = s.seed;
            d["values"] = s.values;
            d["overrides"] = s.overrides;
            return d;
          },
          "index"_a, "run `index`: its seed, factor values and the overrides that make it")
      .def(
          "reproduce_command",
          [](const Campaign& c, long index) {
            if (index < 0 || index >= c.runs()) throw nb::index_error("no such run");
            return reproduce_command(c, campaign_sample(c, index));
          },
          "index"_a, "the `uvms run ... --set ...` command that repeats run `index`");

  m.def("load_campaign", &load_campaign, "path"_a);
  m.def("parse_campaign", &parse_campaign, "text"_a, "source"_a, "dir"_a,
        "a campaign from its text: `source` names it in errors, a relative scenario path is "
        "taken relative to `dir`");

  nb::class_<CampaignRun>(m, "CampaignRun",
                          "One finished run of a campaign, as runs.csv holds it (picklable, so "
                          "that a worker process can hand it back)")
      .def_ro("index", &CampaignRun::index)
      .def_ro("columns", &CampaignRun::columns, "runs.csv's columns")
      .def_ro("row", &CampaignRun::row, "its line of runs.csv")
      .def_ro("passed", &CampaignRun::passed, "every stated band met")
      .def_ro("completed", &CampaignRun::completed)
      .def_ro("log_csv", &CampaignRun::log_csv, "log.csv's text, if asked for")
      .def_ro("summary_json", &CampaignRun::summary_json, "summary.json's text, if asked for")
      .def("__getstate__",
           [](const CampaignRun& r) {
             return nb::make_tuple(r.index, r.columns, r.row, r.passed, r.log_csv, r.summary_json,
                                   r.completed);
           })
      .def("__setstate__", [](CampaignRun& r, const nb::tuple& t) {
        if (t.size() != 7) throw nb::value_error("CampaignRun: not a pickled CampaignRun");
        new (&r) CampaignRun{nb::cast<long>(t[0]),        nb::cast<std::vector<std::string>>(t[1]),
                             nb::cast<std::string>(t[2]), nb::cast<bool>(t[3]),
                             nb::cast<std::string>(t[4]), nb::cast<std::string>(t[5]),
                             nb::cast<bool>(t[6])};
      });

  m.def(
      "run_campaign_index",
      [](const Campaign& c, long index, bool keep_log) {
        if (index < 0 || index >= c.runs()) throw nb::index_error("no such run");
        nb::gil_scoped_release release;
        return run_campaign_index(c, index, keep_log);
      },
      "campaign"_a, "index"_a, "keep_log"_a = false,
      "runs run `index` of the campaign (the GIL released): its runs.csv row, and its log if "
      "asked for");

  nb::class_<CampaignFolder>(m, "CampaignFolder",
                             "A campaign's folder: plan.json, runs.csv, campaign.json, logs/ "
                             "(uvms/campaign/campaign_folder.hpp)")
      .def(nb::init<const Campaign&, const std::string&>(), "campaign"_a, "dir"_a,
           nb::keep_alive<1, 2>())
      .def("todo", &CampaignFolder::todo, "the indices runs.csv does not hold, ascending")
      .def_prop_ro("total", &CampaignFolder::total)
      .def_prop_ro("done", &CampaignFolder::done)
      .def_prop_ro("passed", &CampaignFolder::passed)
      .def_prop_ro("dir", &CampaignFolder::dir)
      .def_prop_ro("runs_csv", &CampaignFolder::runs_csv)
      .def_prop_ro("campaign_json", &CampaignFolder::campaign_json)
      .def("append", &CampaignFolder::append, "run"_a,
           "appends a finished run's row (one write), and its log if it carries one")
      .def(
          "finish",
          [](CampaignFolder& f, int keep_worst) {
            nb::gil_scoped_release release;
            return f.finish(keep_worst);
          },
          "keep_worst"_a = 0,
          "sorts runs.csv, writes campaign.json, keeps the worst runs' logs (run again); "
          "returns whether every run is done");

  m.def("wilson_interval", &wilson_interval, "k"_a, "n"_a,
        "the 95 % Wilson score interval of k successes in n trials");
  m.def("_run_sweep", &sweep, "campaign"_a, "out"_a, "jobs"_a = 0, "keep_logs"_a = "none",
        "keep_worst"_a = 5, "progress"_a = nb::none());
}

}  // namespace uvms::python
