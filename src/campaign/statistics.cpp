// The statistics of a campaign's runs (uvms/campaign/statistics.hpp).
#include "uvms/campaign/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "csv.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms {
namespace {

using json = nlohmann::ordered_json;
using detail::parse_csv_number;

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

// counts of "all bands" and per band over a subset of the rows
struct Tally {
  long runs = 0, all = 0;
  std::vector<long> yes, stated;
  explicit Tally(std::size_t bands) : yes(bands, 0), stated(bands, 0) {}
};

}  // namespace

std::pair<double, double> wilson_interval(long k, long n) {
  if (n <= 0) return {0.0, 1.0};
  const double z = 1.959963984540054;
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn;
  const double d = 1.0 + z * z / nn;
  const double centre = (p + z * z / (2.0 * nn)) / d;
  const double half = z / d * std::sqrt(p * (1.0 - p) / nn + z * z / (4.0 * nn * nn));
  // exact at the ends (the formula's rounding would leave 1 - 1e-16)
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

int distribution_bins(long runs) { return static_cast<int>(std::clamp(runs / 25, 1L, 10L)); }

std::string campaign_statistics(const Campaign& c, const RunsTable& t, int worst_count,
                                std::vector<long>* worst_out) {
  const Bands bands_in = load_scenario(c.scenario, c.overrides).bands;
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(t.columns.begin(), t.columns.end(), name) -
                                    t.columns.begin());
  };
  const std::size_t passed = col("passed"), diverged = col("diverged");
  const long n = static_cast<long>(t.rows.size());
  json j = {{"name", c.name},   {"campaign", c.source}, {"scenario", c.scenario},
            {"runs", c.runs()}, {"runs_done", n},       {"complete", n == c.runs()}};
  json factors = json::array();
  for (const Factor& f : c.factors) {
    json d = {{"key", f.key}, {"kind", factor_kind_name(f.kind)}};
    if (f.kind == Factor::Kind::kGrid) {
      d["levels"] = f.levels;
    } else {
      d["bounds"] = {f.lo, f.hi};
      if (f.kind == Factor::Kind::kNormal) d["mean"] = f.mean, d["sd"] = f.sd;
    }
    factors.push_back(d);
  }
  j["factors"] = factors;
  long all = 0, div = 0;
  for (const auto& [i, r] : t.rows) {
    all += r[passed] == "1";
    div += r[diverged] == "1";
  }
  j["all_bands"] = rate(all, n);
  j["diverged"] = div;

  // the stated bands: (name, value column, pass column)
  struct Check {
    std::string name;
    std::size_t value, pass;
  };
  std::vector<Check> checks;
  json bands = json::object();
  for (std::size_t k = 0; k < t.columns.size(); ++k) {
    if (t.columns[k].rfind("pass_", 0) != 0) continue;
    const std::string name = t.columns[k].substr(5);
    long yes = 0, stated = 0;
    for (const auto& [i, r] : t.rows) {
      if (r[k].empty()) continue;
      ++stated;
      yes += r[k] == "1";
    }
    if (stated > 0) {
      bands[name] = rate(yes, stated);
      bands[name]["band"] = band_of(name, bands_in);
      bands[name]["metric"] = name + "_max";
      checks.push_back({name, col(name + "_max"), k});
    }
  }
  j["bands"] = bands;

  json metrics = json::object();
  const std::size_t first_metric = col("t_stop_s") + 1;
  for (std::size_t k = first_metric; k < t.columns.size(); ++k) {
    if (t.columns[k].rfind("pass_", 0) == 0) continue;
    std::vector<double> v;
    for (const auto& [i, r] : t.rows) {
      const double x = parse_csv_number(r[k]);
      if (std::isfinite(x)) v.push_back(x);
    }
    std::sort(v.begin(), v.end());
    metrics[t.columns[k]] = {{"p50", nullable(percentile(v, 50))},
                             {"p95", nullable(percentile(v, 95))},
                             {"p99", nullable(percentile(v, 99))},
                             {"max", nullable(v.empty() ? NAN : v.back())},
                             {"finite_runs", v.size()}};
  }
  j["metrics"] = metrics;

  const auto count = [&](Tally& tally, const std::vector<std::string>& r) {
    ++tally.runs;
    tally.all += r[passed] == "1";
    for (std::size_t b = 0; b < checks.size(); ++b) {
      const std::string& p = r[checks[b].pass];
      if (p.empty()) continue;
      ++tally.stated[b];
      tally.yes[b] += p == "1";
    }
  };
  const auto rates = [&](const Tally& tally) {
    json per_band = json::object();
    for (std::size_t b = 0; b < checks.size(); ++b) {
      per_band[checks[b].name] = rate(tally.yes[b], tally.stated[b]);
    }
    return json{{"all_bands", rate(tally.all, tally.runs)}, {"bands", per_band}};
  };
  // per level of each grid factor, per bin of each distribution
  json by_factor = json::object();
  for (std::size_t f = 0; f < c.factors.size(); ++f) {
    const Factor& factor = c.factors[f];
    json entries = json::array();
    if (factor.kind == Factor::Kind::kGrid) {
      for (const std::string& level : factor.levels) {
        Tally tally(checks.size());
        for (const auto& [i, r] : t.rows) {
          if (r[1 + f] == level) count(tally, r);
        }
        json e = {{"level", level}};
        e.update(rates(tally));
        entries.push_back(e);
      }
    } else {
      const bool log = factor.kind == Factor::Kind::kLogUniform;
      const double lo = log ? std::log(factor.lo) : factor.lo,
                   hi = log ? std::log(factor.hi) : factor.hi;
      const int bins = distribution_bins(c.runs());
      std::vector<Tally> tallies(static_cast<std::size_t>(bins), Tally(checks.size()));
      for (const auto& [i, r] : t.rows) {
        double x = parse_csv_number(r[1 + f]);
        if (log) x = std::log(x);
        const int b =
            std::clamp(static_cast<int>(std::floor((x - lo) / (hi - lo) * bins)), 0, bins - 1);
        count(tallies[static_cast<std::size_t>(b)], r);
      }
      for (int b = 0; b < bins; ++b) {
        double a = lo + (hi - lo) * b / bins, z = lo + (hi - lo) * (b + 1) / bins;
        if (log) a = std::exp(a), z = std::exp(z);
        if (b == 0) a = factor.lo;  // the bounds as given, not through exp(log(·))
        if (b == bins - 1) z = factor.hi;
        json e = {{"bin", {a, z}}};
        e.update(rates(tallies[static_cast<std::size_t>(b)]));
        entries.push_back(e);
      }
    }
    by_factor[factor.key] = entries;
  }
  j["by_factor"] = by_factor;
  // per cell of each pair of grid factors: the all-bands rate, and each band's
  json grid_maps = json::array();
  for (std::size_t a = 0; a < c.factors.size(); ++a) {
    for (std::size_t b = a + 1; b < c.factors.size(); ++b) {
      const Factor &fa = c.factors[a], &fb = c.factors[b];
      if (fa.kind != Factor::Kind::kGrid || fb.kind != Factor::Kind::kGrid) continue;
      json cells = json::array();
      for (const std::string& la : fa.levels) {
        json row = json::array();
        for (const std::string& lb : fb.levels) {
          Tally tally(checks.size());
          for (const auto& [i, r] : t.rows) {
            if (r[1 + a] == la && r[1 + b] == lb) count(tally, r);
          }
          row.push_back(rates(tally));
        }
        cells.push_back(row);
      }
      grid_maps.push_back({{"factors", {fa.key, fb.key}}, {"cells", cells}});
    }
  }
  j["grid_maps"] = grid_maps;

  // the worst runs: the largest value / band over the stated bands (a diverged run first)
  std::vector<std::pair<double, long>> scored;
  for (const auto& [i, r] : t.rows) {
    double score = r[diverged] == "1" ? std::numeric_limits<double>::infinity() : 0.0;
    for (const Check& ch : checks) {
      if (r[ch.pass].empty()) continue;
      const double x = parse_csv_number(r[ch.value]) / band_of(ch.name, bands_in);
      score = std::isfinite(x) ? std::max(score, x) : std::numeric_limits<double>::infinity();
    }
    scored.emplace_back(score, i);
  }
  std::sort(scored.begin(), scored.end(), [](const auto& x, const auto& y) {
    return x.first > y.first || (x.first == y.first && x.second < y.second);
  });
  json worst = json::array();
  for (std::size_t w = 0; w < scored.size() && static_cast<int>(w) < worst_count; ++w) {
    const Sample s = campaign_sample(c, scored[w].second);
    const auto& r = t.rows.at(s.index);
    json failed = json::array();
    for (const Check& ch : checks) {
      if (r[ch.pass] == "0") failed.push_back(ch.name);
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
  return j.dump(2) + "\n";
}

}  // namespace uvms
