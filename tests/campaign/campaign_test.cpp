// Campaign files and their samples (docs/campaign_format.md): the grid enumerates every cell ×
// replicate once, the distributions stay within their bounds and follow their laws, a Latin
// hypercube puts one run in each stratum, a run's sample depends on its index alone, and a bad
// file is refused naming the line and key.
#include "uvms/campaign/campaign.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "input_error_check.hpp"
#include "uvms/campaign/sweep.hpp"

namespace uvms {
namespace {

Campaign parse(const std::string& text) { return parse_campaign(text, "c.yaml", ""); }

double value(const Sample& s, std::size_t f) { return std::stod(s.values[f]); }

TEST(Campaign, AGridEnumeratesEveryCellAndReplicateOnce) {
  const Campaign c = parse(R"(scenario: case1
seeds: [3, 5]
factors:
  sensors.attitude_noise: [0.001, 0.002]
  controller.delay: [0, 0.025, 0.05]
)");
  ASSERT_EQ(c.cells(), 6);
  ASSERT_EQ(c.runs(), 18);
  std::set<std::string> seen;
  for (long i = 0; i < c.runs(); ++i) {
    const Sample s = campaign_sample(c, i);
    EXPECT_EQ(s.index, i);
    EXPECT_EQ(s.seed, 3 + static_cast<std::uint64_t>(i % 3));  // the seeds range, per cell
    EXPECT_EQ(s.overrides.back(), "seed=" + std::to_string(s.seed));
    seen.insert(s.values[0] + "|" + s.values[1] + "|" + std::to_string(s.seed));
  }
  EXPECT_EQ(seen.size(), 18u);
}

TEST(Campaign, WithoutFactorsItIsTheBaseScenarioOverSeeds) {
  const Campaign c =
      parse("scenario: case2\noverrides: {controller.type: kinematic}\nseeds: [1, 4]\n");
  EXPECT_TRUE(c.factors.empty());
  ASSERT_EQ(c.runs(), 4);
  const Sample s = campaign_sample(c, 3);
  EXPECT_TRUE(s.values.empty());
  EXPECT_EQ(s.overrides, (std::vector<std::string>{"controller.type=kinematic", "seed=4"}));
  EXPECT_EQ(parse("scenario: case2\nseeds: [1, 4]\nfactors: {}\n").runs(), 4);
}

TEST(Campaign, DistributionsStayInBoundsAndFollowTheirLaws) {
  const Campaign c = parse(R"(scenario: case1
runs: 4000
seed: 11
factors:
  controller.added_mass_scale: {uniform: [0.5, 1.5]}
  controller.drag_scale: {normal: {mean: 1.0, sd: 0.1, bounds: [0.7, 1.5]}}
  sensors.position_noise: {log_uniform: [0.0001, 0.01]}
)");
  double sum_u = 0, sum_n = 0, sum_n2 = 0, below_log_mid = 0;
  std::set<std::uint64_t> seeds;
  for (long i = 0; i < c.runs(); ++i) {
    const Sample s = campaign_sample(c, i);
    const double u = value(s, 0), n = value(s, 1), l = value(s, 2);
    ASSERT_TRUE(u >= 0.5 && u <= 1.5) << u;
    ASSERT_TRUE(n >= 0.7 && n <= 1.5) << n;
    ASSERT_TRUE(l >= 1e-4 && l <= 1e-2) << l;
    sum_u += u;
    sum_n += n;
    sum_n2 += n * n;
    below_log_mid += l < 1e-3;  // the geometric middle
    seeds.insert(s.seed);
  }
  const double N = static_cast<double>(c.runs());
  // means within 4 standard errors: uniform σ = 1/√12; the normal, 3 σ above and 3 below (its
  // truncation at 0.7 barely shifts it), σ = 0.1
  EXPECT_NEAR(sum_u / N, 1.0, 4 * (1 / std::sqrt(12.0)) / std::sqrt(N));
  EXPECT_NEAR(sum_n / N, 1.0, 4 * 0.1 / std::sqrt(N) + 1e-3);
  EXPECT_NEAR(std::sqrt(sum_n2 / N - (sum_n / N) * (sum_n / N)), 0.1, 0.01);
  EXPECT_NEAR(below_log_mid / N, 0.5, 4 * 0.5 / std::sqrt(N));
  EXPECT_EQ(seeds.size(), static_cast<std::size_t>(c.runs()));  // a seed per run
}

TEST(Campaign, ASampleDependsOnTheFileAndItsIndexAlone) {
  const std::string text = R"(scenario: case1
runs: 50
seed: 5
factors:
  controller.added_mass_scale: {uniform: [0.5, 1.5]}
)";
  const Campaign a = parse(text), b = parse(text);
  for (long i : {0L, 17L, 49L})
    EXPECT_EQ(campaign_sample(a, i).overrides, campaign_sample(b, i).overrides);
  const Campaign other = parse(text + "  controller.drag_scale: [1.0]\n");
  EXPECT_EQ(campaign_sample(a, 17).values[0], campaign_sample(other, 17).values[0]);
  const Campaign reseeded = parse(std::string(text).replace(text.find("seed: 5"), 7, "seed: 6"));
  EXPECT_NE(campaign_sample(a, 17).values[0], campaign_sample(reseeded, 17).values[0]);
}

TEST(Campaign, ALatinHypercubePutsOneRunInEachStratum) {
  const Campaign c = parse(R"(scenario: case1
runs: 64
sampling: latin_hypercube
factors:
  controller.added_mass_scale: {uniform: [0.5, 1.5]}
  controller.drag_scale: {log_uniform: [0.5, 2.0]}
)");
  std::vector<int> hits_u(64, 0), hits_l(64, 0);
  for (long i = 0; i < c.runs(); ++i) {
    const Sample s = campaign_sample(c, i);
    ++hits_u[static_cast<int>((value(s, 0) - 0.5) * 64)];
    ++hits_l[static_cast<int>((std::log(value(s, 1)) - std::log(0.5)) / std::log(4.0) * 64)];
  }
  EXPECT_TRUE(std::all_of(hits_u.begin(), hits_u.end(), [](int h) { return h == 1; }));
  EXPECT_TRUE(std::all_of(hits_l.begin(), hits_l.end(), [](int h) { return h == 1; }));
}

TEST(Campaign, ReproduceCommandGivesTheRunsOverrides) {
  const Campaign c = parse(
      "scenario: case1\nruns: 2\noverrides: {duration: 5}\nfactors:\n"
      "  controller.delay: [0.01]\n");
  const Sample s = campaign_sample(c, 1);
  EXPECT_EQ(reproduce_command(c, s),
            "uvms run 'case1' --set 'duration=5' --set "
            "'controller.delay=0.01' --set 'seed=" +
                std::to_string(s.seed) + "'");
}

TEST(CampaignError, BadFilesNameTheLineAndKey) {
  using test::throws_input_error;
  auto fails = [](const std::string& text, const std::string& key, int line,
                  const std::string& what) {
    return throws_input_error([&] { parse(text); }, "c.yaml", key, line, what);
  };
  const std::string head = "scenario: case1\nruns: 10\n";
  EXPECT_TRUE(fails(head + "factors:\n  sensors.attitude_noise: [0.001]\nbogus: 1\n", "bogus", 5,
                    "unknown key"));
  EXPECT_TRUE(fails(head + "factors:\n  sensors.atitude_noise: [0.001]\n",
                    "factors.sensors.atitude_noise", 4, "unknown key"));
  EXPECT_TRUE(fails(head + "factors:\n  controller.delay: [0.01, -1]\n", "factors.controller.delay",
                    4, "the scenario refuses -1"));
  EXPECT_TRUE(fails(head + "factors:\n  controller.drag_scale: {uniform: [1.5, 0.5]}\n",
                    "factors.controller.drag_scale.uniform", 4, "lo < hi"));
  EXPECT_TRUE(fails(head + "factors:\n  controller.drag_scale: {log_uniform: [0, 2]}\n",
                    "factors.controller.drag_scale.log_uniform", 4, "must be > 0"));
  EXPECT_TRUE(fails(head + "factors:\n  controller.drag_scale: {normal: {mean: 3, sd: 0.1, "
                           "bounds: [0.5, 1.5]}}\n",
                    "factors.controller.drag_scale.normal.mean", 4, "within the bounds"));
  EXPECT_TRUE(fails("scenario: case1\nruns: 10\nseeds: [1, 2]\nfactors: {}\n", "seeds", 3,
                    "either runs or seeds"));
  EXPECT_TRUE(fails("scenario: nope\nruns: 1\nfactors: {}\n", "scenario", 1,
                    "the base scenario is refused"));
  EXPECT_TRUE(fails("scenario: case1\nruns: 1e7\nfactors:\n  controller.delay: [0, 0.01]\n", "", 1,
                    "at most 10000000"));
  EXPECT_TRUE(fails(head + "factors:\n  seed: [1, 2]\n", "factors.seed", 4, "not a factor"));
}

TEST(Campaign, WilsonIntervals) {
  // 78 of 100 (issue 13's example, 0.69-0.85): centre (p + z²/2n)/(1 + z²/n) = 0.769648,
  // half-width z/(1 + z²/n) √(p(1-p)/n + z²/4n²) = 0.080345, by hand
  const auto [lo, hi] = wilson_interval(78, 100);
  EXPECT_NEAR(lo, 0.68930, 2e-5);
  EXPECT_NEAR(hi, 0.84999, 2e-5);
  // all or none pass: one side at the bound, the other at z²/(n + z²)
  const double z2 = 1.959963984540054 * 1.959963984540054;
  EXPECT_DOUBLE_EQ(wilson_interval(0, 20).first, 0.0);
  EXPECT_NEAR(wilson_interval(0, 20).second, z2 / (20 + z2), 1e-12);
  EXPECT_NEAR(wilson_interval(20, 20).first, 20 / (20 + z2), 1e-12);
  EXPECT_EQ(wilson_interval(0, 0), std::make_pair(0.0, 1.0));
}

}  // namespace
}  // namespace uvms
