// Campaign files: parsing, checks against the base scenario, and the samples
// (docs/campaign_format.md).
#include "uvms/campaign/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

#include "../io/text_file.hpp"
#include "../io/yaml_reader.hpp"
#include "uvms/model/error.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms {
namespace {

using detail::Field;
using detail::Reader;
using detail::Sign;
using detail::YamlNode;

// the largest campaign whose Latin hypercube strata are kept in memory (4 bytes per run and
// factor)
constexpr long kMaxLatinHypercubeRuns = 1'000'000;

// SplitMix64 (Steele, Lea and Flood, 2014): a well-mixed 64-bit value of a 64-bit state, so that
// nearby indices give unrelated streams
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// a stream of uniform numbers for (campaign seed, index, purpose): its own arithmetic, so that
// the values are the same with every standard library
class Stream {
 public:
  Stream(std::uint64_t seed, std::uint64_t index, std::uint64_t purpose)
      : state_(mix(mix(mix(seed) ^ index) ^ purpose)) {}
  std::uint64_t next() { return state_ = mix(state_); }
  /// In [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

// the standard normal distribution function
double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// x in [a, b] with Phi(x) = p, Phi(a) ≤ p ≤ Phi(b), by bisection to the last bit
double Phi_inverse(double p, double a, double b) {
  for (int i = 0; i < 200 && a < b; ++i) {
    const double m = 0.5 * (a + b);
    if (m == a || m == b) break;
    (Phi(m) < p ? a : b) = m;
  }
  return 0.5 * (a + b);
}

// the distribution's value at quantile u in [0, 1)
double quantile(const Factor& f, double u) {
  switch (f.kind) {
    case Factor::Kind::kUniform:
      return f.lo + u * (f.hi - f.lo);
    case Factor::Kind::kLogUniform:
      return std::exp(std::log(f.lo) + u * (std::log(f.hi) - std::log(f.lo)));
    case Factor::Kind::kNormal: {
      const double a = (f.lo - f.mean) / f.sd, b = (f.hi - f.mean) / f.sd;
      const double pa = Phi(a), pb = Phi(b);
      return f.mean + f.sd * Phi_inverse(pa + u * (pb - pa), a, b);
    }
    case Factor::Kind::kGrid:
      break;
  }
  return 0.0;
}

std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// a node as YAML flow text, for an override's value
std::string flow(const YamlNode& n) {
  if (n.is_scalar()) {
    if (!n.is_text()) return n.text();
    std::string quoted = "'";
    for (char c : n.text()) quoted += c == '\'' ? std::string("''") : std::string(1, c);
    return quoted + "'";
  }
  std::string s;
  if (n.is_sequence()) {
    for (const YamlNode& item : n.items()) s += (s.empty() ? "" : ", ") + flow(item);
    return "[" + s + "]";
  }
  if (n.is_map()) {
    for (const auto& [k, v] : n.entries()) s += (s.empty() ? "" : ", ") + flow(k) + ": " + flow(v);
    return "{" + s + "}";
  }
  return "null";
}

// the scenario loader on the base with `extra`; its refusal as an error of the campaign file at
// `f` (the scenario's message kept whole: it names the key and the rule)
void try_scenario(const Reader& r, const Field& f, const Campaign& c,
                  const std::vector<std::string>& extra, const std::string& what) {
  std::vector<std::string> overrides = c.overrides;
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  try {
    load_scenario(c.scenario, overrides);
  } catch (const InputError& e) {
    r.fail(f, what + ": " + e.what());
  }
}

Factor read_factor(const Reader& r, const Field& f) {
  Factor factor;
  factor.key = f.path.substr(std::string("factors.").size());
  factor.line = f.line;
  if (f.node->is_sequence()) {
    for (const Field& level : r.elements(f)) factor.levels.push_back(flow(*level.node));
    if (factor.levels.empty()) r.fail(f, "a grid needs at least one value");
    return factor;
  }
  if (!f.node->is_map() || f.node->size() != 1) {
    r.fail(f,
           "expected a list of values (a grid) or one of {uniform: [lo, hi]}, "
           "{log_uniform: [lo, hi]}, {normal: {mean: M, sd: S, bounds: [lo, hi]}}, got " +
               detail::describe(*f.node));
  }
  r.require_keys(f, {"uniform", "log_uniform", "normal"});
  auto bounds = [&](const Field& b) {
    const Eigen::VectorXd v = r.read_vector(b, 2);
    if (!(v[0] < v[1])) r.fail(b, "bounds must be [lo, hi] with lo < hi");
    factor.lo = v[0];
    factor.hi = v[1];
  };
  if (auto u = r.find(f, "uniform")) {
    factor.kind = Factor::Kind::kUniform;
    bounds(*u);
  } else if (auto l = r.find(f, "log_uniform")) {
    factor.kind = Factor::Kind::kLogUniform;
    bounds(*l);
    if (!(factor.lo > 0.0)) r.fail(*l, "log_uniform bounds must be > 0");
  } else {
    const Field n = r.child(f, "normal");
    factor.kind = Factor::Kind::kNormal;
    r.require_keys(n, {"mean", "sd", "bounds"});
    factor.mean = r.read_number(r.child(n, "mean"));
    factor.sd = r.read_number(r.child(n, "sd"), Sign::kPositive);
    bounds(r.child(n, "bounds"));
    if (!(factor.lo <= factor.mean && factor.mean <= factor.hi)) {
      r.fail(r.child(n, "mean"), "must lie within the bounds");
    }
  }
  return factor;
}

}  // namespace

long Campaign::cells() const {
  long n = 1;
  for (const Factor& f : factors) {
    if (f.kind == Factor::Kind::kGrid) n *= static_cast<long>(f.levels.size());
  }
  return n;
}

Campaign parse_campaign(const std::string& text, const std::string& source,
                        const std::string& dir) {
  const YamlNode root = detail::load_single_document(text, source, "campaign file");
  Reader r(source);
  const Field top{&root, "", detail::line_of(root, 1)};
  if (!root.is_map()) {
    r.fail(top, "expected a map of keys at the top level (is this a campaign file?), got " +
                    detail::describe_shape(root));
  }
  r.require_keys(top, {"name", "description", "scenario", "overrides", "seed", "runs", "seeds",
                       "sampling", "factors"});
  Campaign c;
  c.source = source;
  c.name = std::filesystem::path(source).stem().string();
  if (auto n = r.find(top, "name")) c.name = r.read_name(*n);

  const Field scenario = r.child(top, "scenario");
  c.scenario = r.read_text(scenario);
  const auto builtin = builtin_scenario_names();
  if (std::find(builtin.begin(), builtin.end(), c.scenario) == builtin.end() &&
      std::filesystem::path(c.scenario).is_relative() && !dir.empty()) {
    c.scenario = (std::filesystem::path(dir) / c.scenario).string();
  }
  if (auto o = r.find(top, "overrides")) {
    if (!o->node->is_map()) r.fail(*o, "expected a map of scenario keys to values");
    for (const auto& [k, v] : o->node->entries()) c.overrides.push_back(k.text() + "=" + flow(v));
    try_scenario(r, *o, c, {}, "the base scenario with these overrides is refused");
  } else {
    try_scenario(r, scenario, c, {}, "the base scenario is refused");
  }
  if (auto s = r.find(top, "seed")) c.seed = r.read_uint64(*s);

  const std::optional<Field> runs = r.find(top, "runs"), seeds = r.find(top, "seeds");
  if (runs && seeds) r.fail(*seeds, "give either runs or seeds, not both");
  if (runs) {
    const double n = r.read_number(*runs, Sign::kPositive);
    if (n != std::floor(n)) r.fail(*runs, "must be a whole number");
    c.replicates = static_cast<long>(std::min(n, 1e15));
  } else if (seeds) {
    const Eigen::VectorXd v = r.read_vector(*seeds, 2, Sign::kNonNegative);
    if (v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]) || v[1] < v[0]) {
      r.fail(*seeds, "must be [first, last], whole numbers with first <= last");
    }
    c.seed_range = true;
    c.first_seed = static_cast<std::uint64_t>(v[0]);
    c.replicates = static_cast<long>(std::min(v[1] - v[0] + 1.0, 1e15));
  }
  if (auto s = r.find(top, "sampling")) {
    c.latin_hypercube = r.read_choice(*s, {"random", "latin_hypercube"}) == 1;
  }

  // no factors: the base scenario over seeds alone
  double total = static_cast<double>(c.replicates);
  const std::optional<Field> given = r.find(top, "factors");
  if (given && !given->node->is_map()) r.fail(*given, "expected a map of scenario keys to factors");
  static const std::vector<std::pair<detail::YamlNode, detail::YamlNode>> kNone;
  for (const auto& [k, v] : given ? given->node->entries() : kNone) {
    const Field f{&v, "factors." + k.text(), detail::line_of(v, detail::line_of(k, given->line))};
    Factor factor = read_factor(r, f);
    if (factor.key == "seed") r.fail(f, "the seed is the campaign's (runs or seeds), not a factor");
    if (factor.kind == Factor::Kind::kGrid) {
      total *= static_cast<double>(factor.levels.size());
      for (const std::string& level : factor.levels) {
        try_scenario(r, f, c, {factor.key + "=" + level}, "the scenario refuses " + level);
      }
    } else {
      for (double x : {factor.lo, factor.hi}) {
        try_scenario(r, f, c, {factor.key + "=" + number_text(x)},
                     "the scenario refuses the bound " + number_text(x));
      }
    }
    c.factors.push_back(std::move(factor));
  }
  if (total > static_cast<double>(kMaxCampaignRuns)) {
    r.fail(top, "the campaign has " + number_text(total) + " runs; at most " +
                    std::to_string(kMaxCampaignRuns) + " are allowed");
  }
  if (c.latin_hypercube && total > static_cast<double>(kMaxLatinHypercubeRuns)) {
    r.fail(top, "sampling: latin_hypercube is limited to " +
                    std::to_string(kMaxLatinHypercubeRuns) + " runs");
  }
  if (c.latin_hypercube) {
    // per distribution, a permutation of the strata 0 … n−1 (Fisher-Yates on its own stream)
    const long n = c.runs();
    for (std::size_t f = 0; f < c.factors.size(); ++f) {
      std::vector<std::uint32_t> strata;
      if (c.factors[f].kind != Factor::Kind::kGrid) {
        strata.resize(static_cast<std::size_t>(n));
        std::iota(strata.begin(), strata.end(), 0U);
        Stream perm(c.seed, 0, 2 * f + 2);
        for (long i = n - 1; i > 0; --i) {
          const auto j = static_cast<std::size_t>(perm.next() % static_cast<std::uint64_t>(i + 1));
          std::swap(strata[static_cast<std::size_t>(i)], strata[j]);
        }
      }
      c.strata.push_back(std::move(strata));
    }
  }
  return c;
}

Campaign load_campaign(const std::string& path) {
  const std::string text = detail::read_text_file(path, "campaign file", "");
  return parse_campaign(text, path, std::filesystem::path(path).parent_path().string());
}

Sample campaign_sample(const Campaign& c, long index) {
  Sample s;
  s.index = index;
  const long cell = index / c.replicates, replicate = index % c.replicates;
  s.seed = c.seed_range ? c.first_seed + static_cast<std::uint64_t>(replicate)
                        : mix(mix(c.seed) ^ static_cast<std::uint64_t>(index)) >> 1;
  s.overrides = c.overrides;
  long rest = cell;
  const long n = c.runs();
  for (std::size_t f = 0; f < c.factors.size(); ++f) {
    const Factor& factor = c.factors[f];
    std::string value;
    if (factor.kind == Factor::Kind::kGrid) {
      const long levels = static_cast<long>(factor.levels.size());
      value = factor.levels[static_cast<std::size_t>(rest % levels)];
      rest /= levels;
    } else {
      Stream run(c.seed, static_cast<std::uint64_t>(index), 2 * f + 1);
      double u = run.uniform();
      if (c.latin_hypercube) {
        const double stratum = c.strata[f][static_cast<std::size_t>(index)];
        u = (stratum + u) / static_cast<double>(n);
      }
      value = number_text(quantile(factor, u));
    }
    s.values.push_back(value);
    s.overrides.push_back(factor.key + "=" + value);
  }
  s.overrides.push_back("seed=" + std::to_string(s.seed));
  return s;
}

std::string reproduce_command(const Campaign& c, const Sample& s) {
  auto quote = [](const std::string& t) {
    std::string q = "'";
    for (char ch : t) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return q + "'";
  };
  std::string cmd = "uvms run " + quote(c.scenario);
  for (const std::string& o : s.overrides) cmd += " --set " + quote(o);
  return cmd;
}

const char* factor_kind_name(Factor::Kind kind) {
  switch (kind) {
    case Factor::Kind::kGrid:
      return "grid";
    case Factor::Kind::kUniform:
      return "uniform";
    case Factor::Kind::kNormal:
      return "normal";
    case Factor::Kind::kLogUniform:
      return "log_uniform";
  }
  return "?";
}

}  // namespace uvms
