// A campaign's folder (uvms/campaign/campaign_folder.hpp) and its statistics
// (uvms/campaign/statistics.hpp): runs appended in any order, as a cluster's workers hand them
// back, give the files of run_sweep; a run is appended once; the statistics per grid level, per
// distribution bin and per cell of a pair of grid factors count every row once, and agree with
// one another and with the rows.
#include "uvms/campaign/campaign_folder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "app/app_files.hpp"
#include "uvms/campaign/sweep.hpp"

namespace uvms {
namespace {

namespace fs = std::filesystem;

// 2 × 2 grid cells × 3 seeds, 1 s each
const char* kGrids = R"(name: grids
scenario: case1
overrides: {duration: 1}
seeds: [1, 3]
factors:
  controller.delay: [0, 0.025]
  sensors.attitude_noise: [0.0005, 0.05]
)";

// 60 runs with a uniform and a log-uniform factor
const char* kDistributions = R"(name: distributions
scenario: case1
overrides: {duration: 1}
seed: 3
runs: 60
factors:
  controller.added_mass_scale: {uniform: [0.5, 1.5]}
  sensors.attitude_noise: {log_uniform: [0.0001, 0.05]}
)";

TEST(CampaignFolder, RunsAppendedInAnyOrderGiveTheFilesOfASweep) {
  const Campaign c = parse_campaign(kGrids, "grids.yaml", "");
  const fs::path swept = test::make_temp_dir("uvms_folder_swept"),
                 shuffled = test::make_temp_dir("uvms_folder_shuffled");
  SweepOptions opt;
  opt.out = swept.string();
  opt.jobs = 2;
  run_sweep(c, opt);
  {
    CampaignFolder folder(c, shuffled.string());
    std::vector<long> todo = folder.todo();
    ASSERT_EQ(todo.size(), 12u);
    std::shuffle(todo.begin(), todo.end(), std::mt19937(5));
    for (long i : todo) folder.append(run_campaign_index(c, i));
    EXPECT_THROW(folder.append(run_campaign_index(c, todo[0])), std::invalid_argument);
    EXPECT_TRUE(folder.finish());
    EXPECT_TRUE(folder.todo().empty());
  }
  for (const char* name : {"runs.csv", "campaign.json", "plan.json"}) {
    EXPECT_EQ(test::read_file(swept / name), test::read_file(shuffled / name)) << name;
  }
  fs::remove_all(swept);
  fs::remove_all(shuffled);
}

// the sum over entries of a list of rates
long runs_of(const nlohmann::json& entries) {
  long n = 0;
  for (const auto& e : entries) n += e["all_bands"]["runs"].get<long>();
  return n;
}

TEST(CampaignStatistics, GridLevelsAndCellsCountEveryRowOnce) {
  const Campaign c = parse_campaign(kGrids, "grids.yaml", "");
  const fs::path dir = test::make_temp_dir("uvms_folder_grids");
  SweepOptions opt;
  opt.out = dir.string();
  run_sweep(c, opt);
  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir / "campaign.json"));
  ASSERT_EQ(j["factors"].size(), 2u);
  EXPECT_EQ(j["factors"][1]["kind"], "grid");
  EXPECT_EQ(j["bands"]["base_attitude"]["band"], 0.1);  // case 1's band, rad
  for (const char* key : {"controller.delay", "sensors.attitude_noise"}) {
    EXPECT_EQ(runs_of(j["by_factor"][key]), 12) << key;
  }
  ASSERT_EQ(j["grid_maps"].size(), 1u);
  const auto& map = j["grid_maps"][0];
  EXPECT_EQ(map["factors"], nlohmann::json({"controller.delay", "sensors.attitude_noise"}));
  // each cell holds its 3 seeds; a level's passes are the sum over its row of cells
  long total_passed = 0;
  for (std::size_t a = 0; a < 2; ++a) {
    long passed = 0;
    for (std::size_t b = 0; b < 2; ++b) {
      EXPECT_EQ(map["cells"][a][b]["all_bands"]["runs"], 3);
      passed += map["cells"][a][b]["all_bands"]["passed"].get<long>();
    }
    EXPECT_EQ(passed, j["by_factor"]["controller.delay"][a]["all_bands"]["passed"].get<long>());
    total_passed += passed;
  }
  EXPECT_EQ(total_passed, j["all_bands"]["passed"].get<long>());
  // the 0.05 rad attitude noise breaks the attitude band: the levels differ
  const auto& noise = j["by_factor"]["sensors.attitude_noise"];
  EXPECT_GT(noise[0]["bands"]["base_attitude"]["rate"].get<double>(),
            noise[1]["bands"]["base_attitude"]["rate"].get<double>());
  fs::remove_all(dir);
}

TEST(CampaignStatistics, DistributionBinsCoverTheBoundsAndHoldEveryRun) {
  const Campaign c = parse_campaign(kDistributions, "distributions.yaml", "");
  const fs::path dir = test::make_temp_dir("uvms_folder_distributions");
  SweepOptions opt;
  opt.out = dir.string();
  run_sweep(c, opt);
  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir / "campaign.json"));
  EXPECT_EQ(distribution_bins(60), 2);
  for (const char* key : {"controller.added_mass_scale", "sensors.attitude_noise"}) {
    const auto& bins = j["by_factor"][key];
    ASSERT_EQ(bins.size(), 2u) << key;
    EXPECT_EQ(runs_of(bins), 60) << key;
    EXPECT_DOUBLE_EQ(bins[0]["bin"][1].get<double>(), bins[1]["bin"][0].get<double>());
  }
  const auto& log_bins = j["by_factor"]["sensors.attitude_noise"];
  EXPECT_DOUBLE_EQ(log_bins[0]["bin"][0].get<double>(), 0.0001);
  EXPECT_NEAR(log_bins[0]["bin"][1].get<double>(), std::sqrt(0.0001 * 0.05), 1e-15);  // in log
  EXPECT_NEAR(log_bins[1]["bin"][1].get<double>(), 0.05, 1e-15);
  EXPECT_TRUE(j["grid_maps"].empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace uvms
