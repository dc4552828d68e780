// `uvms sweep` run as a program: a campaign writes runs.csv and campaign.json; a bad campaign
// file is exit 2 naming its line; SIGINT stops the sweep with its finished rows kept (exit 130)
// and the same command goes on to the end, giving the files of an uninterrupted sweep;
// --keep-logs worst:K keeps the logs of the K worst runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "app/app_files.hpp"

namespace uvms {
namespace {

namespace fs = std::filesystem;
using test::read_file;
using test::shell_quote;

class SweepCommand : public ::testing::Test {
 protected:
  void SetUp() override {
#ifndef UVMS_APP_PATH
    GTEST_SKIP() << "the uvms tool is not built (UVMS_BUILD_APP=OFF)";
#else
    dir_ = test::make_temp_dir("uvms_sweep_command_test");
#endif
  }
  void TearDown() override { test::remove_temp_dir(dir_); }
  fs::path campaign(const std::string& text) {
    const fs::path p = dir_ / "c.yaml";
    test::write_file(p, text);
    return p;
  }
  test::RunResult sweep(const std::string& args) {
    return test::run_uvms(dir_, "sweep " + args + " --quiet");
  }
  fs::path dir_;
};

const char* kTwelveRuns = R"(name: twelve
scenario: case1
overrides: {duration: 2}
seeds: [1, 6]
factors:
  controller.delay: [0, 0.025]
)";

TEST_F(SweepCommand, WritesRunsAndStatisticsAndKeepsTheWorstLogs) {
  const fs::path c = campaign(kTwelveRuns);
  const test::RunResult r = sweep(shell_quote(c.string()) + " --jobs 2 --keep-logs worst:2 --out " +
                                  shell_quote((dir_ / "out").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("12 of 12 runs"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(read_file(dir_ / "out" / "campaign.json"));
  EXPECT_EQ(j["runs_done"], 12);
  EXPECT_EQ(j["complete"], true);
  int kept = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "out" / "logs")) {
    EXPECT_TRUE(fs::exists(e.path() / "log.csv")) << e.path();
    ++kept;
  }
  EXPECT_EQ(kept, 2);
  const std::string worst = "run_" + std::to_string(j["worst"][0]["index"].get<int>());
  EXPECT_TRUE(fs::exists(dir_ / "out" / "logs" / worst / "summary.json"));
}

TEST_F(SweepCommand, ABadCampaignIsExitTwoNamingTheLine) {
  const fs::path c = campaign("scenario: case1\nruns: 3\nfactors:\n  controller.delay: [0, -2]\n");
  const test::RunResult r = sweep(shell_quote(c.string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("c.yaml:4: factors.controller.delay: the scenario refuses -2"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(sweep(shell_quote(c.string()) + " --keep-logs best").exit_code, 2);
}

// --dask hands the campaign to the Python package (python/tests/test_campaign.py runs it on a
// cluster); what does not go with it is refused here, and a bad file before Python is looked for
TEST_F(SweepCommand, DaskArgumentsAreCheckedBeforeThePythonPackageIsCalled) {
  const fs::path c = campaign(kTwelveRuns);
  const test::RunResult chunk = sweep(shell_quote(c.string()) + " --chunk 4");
  EXPECT_EQ(chunk.exit_code, 2);
  EXPECT_NE(chunk.err.find("--chunk: is the runs per Dask task: give it with --dask"),
            std::string::npos)
      << chunk.err;
  const test::RunResult jobs = sweep(shell_quote(c.string()) + " --jobs 2 --dask tcp://x:1");
  EXPECT_EQ(jobs.exit_code, 2);
  EXPECT_NE(jobs.err.find("--jobs: is this machine's threads"), std::string::npos) << jobs.err;
  const fs::path bad = campaign("scenario: case1\nruns: 3\nfactors:\n  nope: [1, 2]\n");
  const test::RunResult refused = sweep(shell_quote(bad.string()) + " --dask tcp://x:1");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("c.yaml:4"), std::string::npos) << refused.err;
}

TEST_F(SweepCommand, SigintStopsWithTheRowsKeptAndTheSameCommandGoesOn) {
  // 1000 runs of 2 s on one thread, a few seconds: signalled once rows appear
  const fs::path c =
      campaign("name: long\nscenario: case1\noverrides: {duration: 2}\nruns: 1000\nfactors: {}\n");
  const fs::path out = dir_ / "out";
  const std::string cmd = shell_quote(UVMS_APP_PATH) + " sweep " + shell_quote(c.string()) +
                          " --quiet --jobs 1 --out " + shell_quote(out.string());
  const std::string script =
      "(" + cmd + " > /dev/null 2> " + shell_quote((dir_ / "err.txt").string()) +
      " & pid=$!; n=0; while [ ! -s " + shell_quote((out / "runs.csv").string()) +
      " ] && [ $n -lt 400 ]; do sleep 0.05; n=$((n + 1)); done; "
      "sleep 0.2; kill -INT $pid; wait $pid; echo $? > " +
      shell_quote((dir_ / "rc.txt").string()) + ")";
  ASSERT_EQ(std::system(script.c_str()), 0);
  EXPECT_EQ(std::stoi(read_file(dir_ / "rc.txt")), 130) << read_file(dir_ / "err.txt");
  const nlohmann::json partial = nlohmann::json::parse(read_file(out / "campaign.json"));
  EXPECT_EQ(partial["complete"], false);
  const int done = partial["runs_done"].get<int>();
  EXPECT_GT(done, 0);
  EXPECT_LT(done, 1000);
  // the same command goes on: every index once
  const test::RunResult again =
      test::run_uvms(dir_, "sweep " + shell_quote(c.string()) + " --quiet --jobs 2 --out " +
                               shell_quote(out.string()));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find(std::to_string(done) + " before"), std::string::npos) << again.out;
  const std::string rows = read_file(out / "runs.csv");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 1001);
  const nlohmann::json j = nlohmann::json::parse(read_file(out / "campaign.json"));
  EXPECT_EQ(j["runs_done"], 1000);
  EXPECT_EQ(j["complete"], true);
}

}  // namespace
}  // namespace uvms
