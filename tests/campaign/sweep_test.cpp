// Running a campaign (uvms/campaign/sweep.hpp): runs.csv does not depend on the number of threads;
// a sweep stopped part way keeps every finished row and a second sweep into the same folder runs
// only the rest, giving the same files as one uninterrupted sweep; a run that diverges is
// recorded as diverged and the campaign goes on; a folder holding another campaign is refused;
// campaign.json's rates are the rows'.
#include "uvms/campaign/sweep.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/app_files.hpp"
#include "uvms/campaign/campaign.hpp"
#include "uvms/model/error.hpp"

namespace uvms {
namespace {

namespace fs = std::filesystem;

// 2 delays × 2 currents (the second one diverges) × 3 seeds, 1 s each
const char* kCampaign = R"(name: small
scenario: case1
overrides: {duration: 1}
seeds: [1, 3]
factors:
  controller.delay: [0, 0.025]
  current: [[0, 0, 0], [100000, 0, 0]]
)";

SweepResult sweep(const Campaign& c, const fs::path& out, int jobs,
                  const std::atomic<bool>* stop = nullptr,
                  std::function<void(const SweepProgress&)> progress = {}) {
  SweepOptions opt;
  opt.out = out.string();
  opt.jobs = jobs;
  opt.stop = stop;
  opt.progress = std::move(progress);
  return run_sweep(c, opt);
}

TEST(Sweep, ResultsDoNotDependOnTheNumberOfThreads) {
  const Campaign c = parse_campaign(kCampaign, "small.yaml", "");
  const fs::path one = test::make_temp_dir("uvms_sweep_one"),
                 two = test::make_temp_dir("uvms_sweep_two");
  const SweepResult a = sweep(c, one, 1), b = sweep(c, two, 2);
  EXPECT_TRUE(a.complete && b.complete);
  EXPECT_EQ(a.done_now, 12);
  EXPECT_EQ(test::read_file(one / "runs.csv"), test::read_file(two / "runs.csv"));
  EXPECT_EQ(test::read_file(one / "campaign.json"), test::read_file(two / "campaign.json"));
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST(Sweep, ADivergingRunIsRecordedAndTheCampaignGoesOn) {
  const Campaign c = parse_campaign(kCampaign, "small.yaml", "");
  const fs::path dir = test::make_temp_dir("uvms_sweep_diverge");
  sweep(c, dir, 2);
  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir / "campaign.json"));
  EXPECT_EQ(j["runs_done"], 12);
  EXPECT_EQ(j["diverged"], 6);  // every run with the 100 km/s current
  EXPECT_EQ(j["bands"]["base_position"]["runs"], 12);
  EXPECT_EQ(j["bands"]["base_position"]["passed"], 6);  // diverged runs fail it
  // the grid level with the current fails every band; the worst runs are the diverged ones
  const auto& levels = j["by_factor"]["current"];
  EXPECT_EQ(levels[1]["level"], "[100000, 0, 0]");
  EXPECT_EQ(levels[1]["bands"]["base_position"]["passed"], 0);
  EXPECT_EQ(levels[0]["bands"]["base_position"]["passed"], 6);
  EXPECT_EQ(j["worst"][0]["outcome"], "non_finite");
  EXPECT_NE(j["worst"][0]["command"].get<std::string>().find("--set 'current=[100000, 0, 0]'"),
            std::string::npos);
  // the late window after a 1 s run has no rows: not judged, and the runs that meet every other
  // band pass (the level without the current: its 6 runs)
  EXPECT_FALSE(j["bands"].contains("tipR_position_late"));
  EXPECT_EQ(levels[0]["all_bands"]["passed"], 6);
  EXPECT_EQ(levels[1]["all_bands"]["passed"], 0);
  fs::remove_all(dir);
}

TEST(Sweep, AStoppedSweepResumesWithoutRunningAnIndexTwice) {
  const Campaign c = parse_campaign(kCampaign, "small.yaml", "");
  const fs::path whole = test::make_temp_dir("uvms_sweep_whole"),
                 parts = test::make_temp_dir("uvms_sweep_parts");
  sweep(c, whole, 1);
  // stop after the fifth run, as SIGINT would (the runs in flight finish)
  std::atomic<bool> stop{false};
  const SweepResult first = sweep(c, parts, 1, &stop, [&](const SweepProgress& p) {
    if (p.done_now == 5) stop = true;
  });
  EXPECT_FALSE(first.complete);
  EXPECT_EQ(first.done_now, 5);
  const nlohmann::json partial = nlohmann::json::parse(test::read_file(parts / "campaign.json"));
  EXPECT_EQ(partial["complete"], false);
  EXPECT_EQ(partial["runs_done"], 5);
  // a row cut short by a full disk or a kill: dropped on resume, its run done again
  {
    std::ofstream cut(parts / "runs.csv", std::ios::app);
    cut << "7,0.025,\"[0, 0";
  }
  const SweepResult second = sweep(c, parts, 2);
  EXPECT_TRUE(second.complete);
  EXPECT_EQ(second.done_before, 5);
  EXPECT_EQ(second.done_now, 7);
  EXPECT_EQ(test::read_file(parts / "runs.csv"), test::read_file(whole / "runs.csv"));
  EXPECT_EQ(test::read_file(parts / "campaign.json"), test::read_file(whole / "campaign.json"));
  // nothing left to do: a third sweep runs nothing
  EXPECT_EQ(sweep(c, parts, 2).done_now, 0);
  fs::remove_all(whole);
  fs::remove_all(parts);
}

TEST(Sweep, AFolderOfAnotherCampaignIsRefused) {
  const Campaign c = parse_campaign(kCampaign, "small.yaml", "");
  const fs::path dir = test::make_temp_dir("uvms_sweep_other");
  std::atomic<bool> stop{true};  // writes the plan, runs nothing
  sweep(c, dir, 1, &stop);
  std::string other_text = kCampaign;
  other_text.replace(other_text.find("seeds: [1, 3]"), 13, "seeds: [1, 4]");
  const Campaign other = parse_campaign(other_text, "small.yaml", "");
  try {
    sweep(other, dir, 1);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds the runs of another campaign"), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace uvms
