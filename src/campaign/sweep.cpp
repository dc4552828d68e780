// Running a campaign on a pool of threads, with rows that are never lost or repeated
// (uvms/campaign/sweep.hpp).
#include "uvms/campaign/sweep.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "uvms/model/error.hpp"
#include "uvms/scenario/run_files.hpp"
#include "uvms/scenario/run_log.hpp"
#include "uvms/scenario/runner.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

constexpr const char* kRunsFile = "runs.csv";
constexpr const char* kPlanFile = "plan.json";
constexpr const char* kCampaignFile = "campaign.json";

// ---- the plan: what a folder's runs belong to ------------------------------------------------

// FNV-1a, 64 bits, of the campaign's definition: a folder's rows belong to one plan
std::string fingerprint(const Campaign& c) {
  std::string text = c.scenario + '\n' + std::to_string(c.seed) + '\n' +
                     std::to_string(c.replicates) + '\n' + std::to_string(c.seed_range) + '\n' +
                     std::to_string(c.first_seed) + '\n' + std::to_string(c.latin_hypercube);
  for (const std::string& o : c.overrides) text += '\n' + o;
  for (const Factor& f : c.factors) {
    text += '\n' + f.key + ':' + std::to_string(static_cast<int>(f.kind));
    for (const std::string& l : f.levels) text += ',' + l;
    for (double x : {f.lo, f.hi, f.mean, f.sd}) text += ',' + std::to_string(x);
  }
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

void write_whole(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp.string() + ": " + ec.message());
}

// ---- rows ---------------------------------------------------------------------------------

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::string number(double x) {
  if (!std::isfinite(x)) return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

double parse_number(const std::string& s) {
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  double x = 0.0;
  std::from_chars(s.data(), s.data() + s.size(), x);
  return x;
}

const char* axis_name(const ErrorMetrics& e, int a) {
  static const char* xyz[] = {"x", "y", "z"};
  static const char* rpy[] = {"roll", "pitch", "yaw"};
  return e.unit == "rad" ? rpy[a] : xyz[a];
}

std::string check_name(const BandCheck& b) { return b.metric + (b.late ? "_late" : ""); }

// the columns of runs.csv for a campaign whose runs summarise as `s`
std::vector<std::string> header(const Campaign& c, const RunSummary& s) {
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

// `late_possible`: the scenario runs past the late window's start (so that a run which stopped
// before it has failed its late bands too)
std::string row_text(const Sample& sample, const RunSummary& s, bool late_possible) {
  std::vector<std::string> f = {std::to_string(sample.index)};
  for (const std::string& v : sample.values) f.push_back(v);
  const bool diverged = s.status.outcome == RunStatus::Outcome::kNonFinite;
  f.push_back(std::to_string(sample.seed));
  f.push_back(outcome_name(s.status.outcome));
  f.push_back(diverged ? "1" : "0");
  f.push_back(s.passed() ? "1" : "0");  // false for a run that did not complete
  f.push_back(number(s.status.t_stop));
  // per band: 1 pass, 0 fail (a diverged run fails every stated band), empty when the band is
  // not stated or its window has no rows (a late window after a short run's end)
  for (const BandCheck& b : s.checks) {
    f.push_back(number(b.value));
    const bool judged =
        b.status == BandCheck::Status::kPass || b.status == BandCheck::Status::kFail ||
        (diverged && b.status == BandCheck::Status::kNoData && (!b.late || late_possible));
    f.push_back(!judged ? "" : (b.status == BandCheck::Status::kPass && !diverged ? "1" : "0"));
  }
  for (const ErrorMetrics& e : s.errors) {
    for (double x : e.max_abs) f.push_back(number(x));
    for (double x : e.max_abs_late) f.push_back(number(x));
    for (double x : e.rms) f.push_back(number(x));
  }
  std::string line;
  for (std::size_t i = 0; i < f.size(); ++i) (line += i ? "," : "") += csv_field(f[i]);
  return line + '\n';
}

struct Table {
  std::vector<std::string> header;
  std::map<long, std::vector<std::string>> rows;  // by index
};

// runs.csv as far as it is whole: a last line without its newline (a write cut short) is cut
// off the file
Table read_runs(const fs::path& path) {
  Table t;
  std::ifstream in(path, std::ios::binary);
  if (!in) return t;
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  const std::size_t whole = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  if (whole != text.size()) fs::resize_file(path, whole);
  std::istringstream lines(text.substr(0, whole));
  std::string line;
  if (std::getline(lines, line)) t.header = split_csv(line);
  while (std::getline(lines, line)) {
    std::vector<std::string> f = split_csv(line);
    if (f.size() != t.header.size()) {
      throw InputError(path.string(), 0, "",
                       "a row has " + std::to_string(f.size()) + " fields, the header " +
                           std::to_string(t.header.size()));
    }
    t.rows[std::stol(f[0])] = std::move(f);
  }
  return t;
}

// ---- statistics ---------------------------------------------------------------------------

json rate(long k, long n) {
  const auto [lo, hi] = wilson_interval(k, n);
  return {{"passed", k},
          {"runs", n},
          {"rate", n > 0 ? static_cast<double>(k) / static_cast<double>(n) : 0.0},
          {"wilson95", {lo, hi}}};
}

// nearest-rank percentile of sorted finite values
double percentile(const std::vector<double>& v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto r = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, r == 0 ? 0 : r - 1)];
}

json nullable(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

// the band of a check (runs.csv's name: base_position, tipR_position_late, ...)
double band_of(const std::string& check, const Bands& b) {
  const bool late = check.size() > 5 && check.compare(check.size() - 5, 5, "_late") == 0;
  if (check.rfind("base_position", 0) == 0) return b.base_position;
  if (check.rfind("base_attitude", 0) == 0) return b.base_attitude;
  return late ? b.tip_position_late : b.tip_position;
}

json statistics(const Campaign& c, const Table& t, long total, int worst_count,
                const Bands& bands_in, std::vector<long>* worst_out) {
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(t.header.begin(), t.header.end(), name) -
                                    t.header.begin());
  };
  const std::size_t passed = col("passed"), diverged = col("diverged");
  const long n = static_cast<long>(t.rows.size());
  json j = {{"name", c.name}, {"campaign", c.source}, {"scenario", c.scenario},
            {"runs", total},  {"runs_done", n},       {"complete", n == total}};
  long all = 0, div = 0;
  for (const auto& [i, r] : t.rows) {
    all += r[passed] == "1";
    div += r[diverged] == "1";
  }
  j["all_bands"] = rate(all, n);
  j["diverged"] = div;
  json bands = json::object();
  std::vector<std::pair<std::size_t, std::size_t>> checks;  // (value column, pass column)
  for (std::size_t k = 0; k < t.header.size(); ++k) {
    if (t.header[k].rfind("pass_", 0) != 0) continue;
    const std::string name = t.header[k].substr(5);
    long yes = 0, stated = 0;
    for (const auto& [i, r] : t.rows) {
      if (r[k].empty()) continue;
      ++stated;
      yes += r[k] == "1";
    }
    if (stated > 0) {
      bands[name] = rate(yes, stated);
      checks.emplace_back(col(name + "_max"), k);
    }
  }
  j["bands"] = bands;
  json metrics = json::object();
  const std::size_t first_metric = col("t_stop_s") + 1;
  for (std::size_t k = first_metric; k < t.header.size(); ++k) {
    if (t.header[k].rfind("pass_", 0) == 0) continue;
    std::vector<double> v;
    for (const auto& [i, r] : t.rows) {
      const double x = parse_number(r[k]);
      if (std::isfinite(x)) v.push_back(x);
    }
    std::sort(v.begin(), v.end());
    metrics[t.header[k]] = {{"p50", nullable(percentile(v, 50))},
                            {"p95", nullable(percentile(v, 95))},
                            {"p99", nullable(percentile(v, 99))},
                            {"max", nullable(v.empty() ? NAN : v.back())},
                            {"finite_runs", v.size()}};
  }
  j["metrics"] = metrics;
  // per level of each grid factor: the rate of all bands and of each band
  json by_factor = json::object();
  for (std::size_t f = 0; f < c.factors.size(); ++f) {
    const Factor& factor = c.factors[f];
    if (factor.kind != Factor::Kind::kGrid) continue;
    json levels = json::array();
    for (const std::string& level : factor.levels) {
      long k = 0, m = 0;
      json per_band = json::object();
      std::vector<long> yes(checks.size(), 0), stated(checks.size(), 0);
      for (const auto& [i, r] : t.rows) {
        if (r[1 + f] != level) continue;
        ++m;
        k += r[passed] == "1";
        for (std::size_t b = 0; b < checks.size(); ++b) {
          const std::string& p = r[checks[b].second];
          if (p.empty()) continue;
          ++stated[b];
          yes[b] += p == "1";
        }
      }
      for (std::size_t b = 0; b < checks.size(); ++b) {
        per_band[t.header[checks[b].second].substr(5)] = rate(yes[b], stated[b]);
      }
      levels.push_back({{"level", level}, {"all_bands", rate(k, m)}, {"bands", per_band}});
    }
    by_factor[factor.key] = levels;
  }
  j["by_factor"] = by_factor;
  // the worst runs: the largest value / band over the stated bands (a diverged run first)
  std::vector<std::pair<double, long>> scored;
  for (const auto& [i, r] : t.rows) {
    double score = r[diverged] == "1" ? std::numeric_limits<double>::infinity() : 0.0;
    for (const auto& [value_col, pass_col] : checks) {
      if (r[pass_col].empty()) continue;
      const double x = parse_number(r[value_col]) / band_of(t.header[pass_col].substr(5), bands_in);
      score = std::isfinite(x) ? std::max(score, x) : std::numeric_limits<double>::infinity();
    }
    scored.emplace_back(score, i);
  }
  std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) {
    return a.first > b.first || (a.first == b.first && a.second < b.second);
  });
  json worst = json::array();
  for (std::size_t w = 0; w < scored.size() && static_cast<int>(w) < worst_count; ++w) {
    const Sample s = campaign_sample(c, scored[w].second);
    const auto& r = t.rows.at(s.index);
    json failed = json::array();
    for (const auto& [value_col, pass_col] : checks) {
      if (r[pass_col] == "0") failed.push_back(t.header[pass_col].substr(5));
    }
    worst.push_back({{"index", s.index},
                     {"score", nullable(scored[w].first)},
                     {"seed", s.seed},
                     {"outcome", r[col("outcome")]},
                     {"failed_bands", failed},
                     {"command", reproduce_command(c, s)}});
    if (worst_out) worst_out->push_back(s.index);
  }
  j["worst"] = worst;
  return j;
}

}  // namespace

std::pair<double, double> wilson_interval(long k, long n) {
  if (n <= 0) return {0.0, 1.0};
  const double z = 1.959963984540054;
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn;
  const double d = 1.0 + z * z / nn;
  const double centre = (p + z * z / (2.0 * nn)) / d;
  const double half = z / d * std::sqrt(p * (1.0 - p) / nn + z * z / (4.0 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

SweepResult run_sweep(const Campaign& c, const SweepOptions& opt) {
  const fs::path dir(opt.out);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw std::runtime_error("cannot create the campaign folder " + dir.string() +
                             (ec ? ": " + ec.message() : ""));
  }
  // the plan: a folder holds the runs of one campaign definition
  const std::string plan = fingerprint(c);
  const fs::path plan_path = dir / kPlanFile;
  if (fs::exists(plan_path)) {
    std::ifstream in(plan_path);
    json p;
    try {
      in >> p;
    } catch (const json::exception&) {
      throw InputError(plan_path.string(), 0, "", "is not the JSON a sweep writes");
    }
    if (p.value("fingerprint", "") != plan) {
      throw InputError(dir.string(), 0, "",
                       "holds the runs of another campaign (" + p.value("campaign", "?") +
                           ", plan " + p.value("fingerprint", "?") + "; this one's is " + plan +
                           "): give another --out, or remove the folder");
    }
  } else {
    write_whole(
        plan_path,
        json({{"campaign", c.source}, {"name", c.name}, {"runs", c.runs()}, {"fingerprint", plan}})
                .dump(2) +
            "\n");
  }
  const fs::path runs_path = dir / kRunsFile;
  Table table = read_runs(runs_path);

  SweepResult result;
  result.total = c.runs();
  result.done_before = static_cast<long>(table.rows.size());
  result.runs_csv = runs_path.string();
  result.campaign_json = (dir / kCampaignFile).string();
  std::vector<long> todo;
  for (long i = 0; i < result.total; ++i) {
    if (!table.rows.count(i)) todo.push_back(i);
  }

  const int jobs =
      std::max(1, opt.jobs > 0 ? opt.jobs : static_cast<int>(std::thread::hardware_concurrency()));
  const bool keep_all = opt.keep_logs == SweepOptions::KeepLogs::kAll;
  std::mutex mutex;  // the file, the header check, the progress and the first error
  int fd = -1;
  std::string header_line;
  if (!table.header.empty()) {
    for (std::size_t k = 0; k < table.header.size(); ++k) {
      (header_line += k ? "," : "") += csv_field(table.header[k]);
    }
    header_line += '\n';
  }
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  std::atomic<long> next{0};
  long passed_so_far = 0, done_now = 0;
  // the `passed` column follows index, the factors, seed, outcome and diverged (header())
  const std::size_t passed_column = 4 + c.factors.size();
  for (const auto& [i, r] : table.rows) passed_so_far += r[passed_column] == "1";
  const auto start = std::chrono::steady_clock::now();

  auto write_row = [&](const std::string& text) {
    const char* p = text.data();
    std::size_t left = text.size();
    while (left > 0) {
      const ssize_t n = ::write(fd, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        throw std::runtime_error("cannot write " + runs_path.string() + ": " +
                                 std::strerror(errno));
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  };

  auto worker = [&] {
    while (!failed.load() && !(opt.stop && opt.stop->load())) {
      const long k = next++;
      if (k >= static_cast<long>(todo.size())) break;
      try {
        const Sample s = campaign_sample(c, todo[static_cast<std::size_t>(k)]);
        const Scenario sc = load_scenario(c.scenario, s.overrides);
        const RunLog log =
            run_scenario(sc, {}, {}, keep_all ? RunLog::Rows::kAll : RunLog::Rows::kLast);
        const RunSummary summary =
            log.summarize(sc.bands, keep_all ? scenario_to_json(sc) : std::string());
        if (keep_all) {
          RunFiles files((dir / "logs" / ("run_" + std::to_string(s.index))).string());
          log.write_csv(files.log_temp());
          files.commit(summary.json(), !log.status().completed());
        }
        const std::string row = row_text(s, summary, sc.bands.late_after <= sc.duration);
        std::lock_guard<std::mutex> lock(mutex);
        if (fd < 0) {
          // the header from the first run (every run of a campaign has the same checks)
          std::string h;
          const std::vector<std::string> names = header(c, summary);
          for (std::size_t i = 0; i < names.size(); ++i) (h += i ? "," : "") += csv_field(names[i]);
          h += '\n';
          if (!header_line.empty() && h != header_line) {
            throw InputError(runs_path.string(), 1, "",
                             "its columns are not this campaign's runs' (another scenario?)");
          }
          fd = ::open(runs_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
          if (fd < 0) {
            throw std::runtime_error("cannot open " + runs_path.string() + ": " +
                                     std::strerror(errno));
          }
          if (header_line.empty()) write_row(h);
          header_line = h;
        }
        write_row(row);
        ++done_now;
        passed_so_far += summary.passed();
        if (opt.progress) {
          SweepProgress pr;
          pr.done = result.done_before + done_now;
          pr.total = result.total;
          pr.passed = passed_so_far;
          pr.done_now = done_now;
          pr.seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          opt.progress(pr);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<long>(jobs, static_cast<long>(todo.size())); ++t) {
    pool.emplace_back(worker);
  }
  worker();
  for (std::thread& t : pool) t.join();
  if (fd >= 0) ::close(fd);
  result.done_now = done_now;
  if (error) std::rethrow_exception(error);

  // runs.csv sorted by index, then the statistics of every row
  table = read_runs(runs_path);
  result.complete = static_cast<long>(table.rows.size()) == result.total;
  if (!table.header.empty()) {
    std::string text = header_line;
    for (const auto& [i, r] : table.rows) {
      for (std::size_t k = 0; k < r.size(); ++k) (text += k ? "," : "") += csv_field(r[k]);
      text += '\n';
    }
    write_whole(runs_path, text);
  }
  const int worst_count =
      opt.keep_logs == SweepOptions::KeepLogs::kWorst ? std::max(opt.keep_worst, 5) : 5;
  std::vector<long> worst;
  if (!table.header.empty()) {
    const Bands bands = load_scenario(c.scenario, c.overrides).bands;
    const json stats = statistics(c, table, result.total, worst_count, bands, &worst);
    write_whole(result.campaign_json, stats.dump(2) + "\n");
  }
  // the worst runs' logs: run again (a run is a function of its index)
  if (opt.keep_logs == SweepOptions::KeepLogs::kWorst && result.complete) {
    for (std::size_t w = 0; w < worst.size() && static_cast<int>(w) < opt.keep_worst; ++w) {
      const Sample s = campaign_sample(c, worst[w]);
      const Scenario sc = load_scenario(c.scenario, s.overrides);
      const RunLog log = run_scenario(sc);
      RunFiles files((dir / "logs" / ("run_" + std::to_string(s.index))).string());
      log.write_csv(files.log_temp());
      files.commit(log.summarize(sc.bands, scenario_to_json(sc)).json(), !log.status().completed());
    }
  }
  return result;
}

}  // namespace uvms
