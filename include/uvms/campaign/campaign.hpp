#pragma once
/// \file
/// Campaign files (docs/campaign_format.md): one base scenario run many times, over seeds and
/// over factors, each factor a scenario key with a list of values (a grid) or a distribution
/// (uniform, normal, log-uniform, each within bounds) sampled by a seeded generator, randomly or
/// by Latin hypercube. campaign_samples() lists every run: its index, the --set overrides that
/// make it and its seed, which depend on the campaign file and the index alone.

#include <cstdint>
#include <string>
#include <vector>

namespace uvms {

/// One factor of a campaign: a scenario key and how its values are chosen.
struct Factor {
  enum class Kind { kGrid, kUniform, kNormal, kLogUniform };
  std::string key;  ///< a scenario key, as --set takes it (controller.delay)
  Kind kind = Kind::kGrid;
  std::vector<std::string> levels;  ///< kGrid: each value as YAML text
  double lo = 0.0, hi = 0.0;        ///< the bounds (every distribution)
  double mean = 0.0, sd = 0.0;      ///< kNormal: truncated to [lo, hi]
  int line = 0;                     ///< where the campaign file gives it
};

struct Campaign {
  std::string name;                    ///< the file's `name`, or its file name without extension
  std::string source;                  ///< the campaign file
  std::string scenario;                ///< the base scenario: a built-in name or a path (resolved)
  std::vector<std::string> overrides;  ///< KEY=VALUE applied to every run, before the factors
  std::uint64_t seed = 1;              ///< the campaign's own seed (factor sampling, run seeds)
  /// Replicates per grid cell: `runs`, or the size of the `seeds` range.
  long replicates = 1;
  /// With `seeds: [first, last]`, replicate r runs with scenario seed first + r; otherwise each
  /// run's seed is drawn from the campaign seed and the run's index.
  bool seed_range = false;
  std::uint64_t first_seed = 1;
  bool latin_hypercube = false;  ///< `sampling: latin_hypercube`
  std::vector<Factor> factors;   ///< in file order
  /// With latin_hypercube: per factor (empty for a grid), run i's stratum of the runs() equal
  /// strata, a permutation drawn from the seed (parse_campaign() fills it).
  std::vector<std::vector<std::uint32_t>> strata;

  /// The number of grid cells (the product of the grid factors' level counts; 1 without any).
  long cells() const;
  /// Every run: cells() × replicates.
  long runs() const { return cells() * replicates; }
};

/// "grid", "uniform", "normal" or "log_uniform" (campaign.json's `kind`).
const char* factor_kind_name(Factor::Kind kind);

/// The most runs one campaign may have.
inline constexpr long kMaxCampaignRuns = 10'000'000;

/// One run of a campaign.
struct Sample {
  long index = 0;
  std::uint64_t seed = 1;              ///< the scenario's seed
  std::vector<std::string> values;     ///< per factor, as written into the override
  std::vector<std::string> overrides;  ///< the campaign's, then one per factor, then seed=
};

/// Reads a campaign file. Throws InputError naming the file, line and key for: unknown or
/// missing keys, a factor whose key the base scenario does not have or whose values it refuses
/// (each grid level and each distribution's bounds are tried on the scenario loader), impossible
/// ranges (lo ≥ hi, sd ≤ 0, a log-uniform bound ≤ 0, a normal mean outside its bounds), both or
/// neither of `runs` and `seeds`, and more than kMaxCampaignRuns runs.
Campaign load_campaign(const std::string& path);
/// The same from text; `source` names it, and a relative scenario path is taken relative to
/// `dir`.
Campaign parse_campaign(const std::string& text, const std::string& source, const std::string& dir);

/// Run `index` of the campaign (0 ≤ index < runs()): the grid cell index / replicates, the
/// replicate index % replicates, the distributions' values and the seed from (seed, index)
/// alone (Latin hypercube strata from the seed and the number of runs).
Sample campaign_sample(const Campaign& campaign, long index);

/// "uvms run SCENARIO --set K=V ..." for a sample, shell-quoted: the command that repeats it.
std::string reproduce_command(const Campaign& campaign, const Sample& sample);

}  // namespace uvms
