// `uvms run` never loses or mismatches a result (issue 11): a completed run renames log.csv and
// summary.json into place; a run stopped by SIGINT or SIGTERM, or at a non-finite state, is kept
// as log.partial.csv and summary.partial.json with a non-zero exit; a run that fails leaves the
// previous run's files as they were and no temporary file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "app/app_files.hpp"

namespace uvms {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::read_file;
using test::shell_quote;

class RunCommand : public ::testing::Test {
 protected:
  void SetUp() override {
#ifndef UVMS_APP_PATH
    GTEST_SKIP() << "the uvms tool is not built (UVMS_BUILD_APP=OFF)";
#else
    dir_ = test::make_temp_dir("uvms_run_command_test");
    out_ = dir_ / "out";
#endif
  }
  void TearDown() override { test::remove_temp_dir(dir_); }

  test::RunResult run(const std::string& args, const std::string& env = "") {
    return test::run_uvms(dir_, "run " + args + " --quiet --out " + shell_quote(out_.string()),
                          env);
  }

  // the names in the output folder, as one sorted text
  std::string listing() const {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(out_)) names.insert(e.path().filename().string());
    std::string text;
    for (const std::string& n : names) text += n + " ";
    return text;
  }

  fs::path dir_, out_;
};

TEST_F(RunCommand, AFailedRunLeavesThePreviousRunUntouched) {
  ASSERT_EQ(run("case1 --set duration=1").exit_code, 0);
  const std::string log = read_file(out_ / "log.csv"), summary = read_file(out_ / "summary.json");
  // a full disk, as a file-size limit smaller than the log: the write fails, the run with it
  const test::RunResult r = run("case1 --set duration=3", "ulimit -f 64;");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("uvms: error: "), std::string::npos) << r.err;
  EXPECT_EQ(read_file(out_ / "log.csv"), log);
  EXPECT_EQ(read_file(out_ / "summary.json"), summary);
  EXPECT_EQ(listing(), "log.csv summary.json ");
}

TEST_F(RunCommand, ANonFiniteStateStopsTheRunWithItsPartialFiles) {
  ASSERT_EQ(run("case1 --set duration=1").exit_code, 0);
  const std::string log = read_file(out_ / "log.csv");
  const test::RunResult r = run("case1 --set 'current=[1e5, 0, 0]'");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("the plant state became non-finite"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(out_ / "log.csv"), log);
  const json s = json::parse(read_file(out_ / "summary.partial.json"));
  EXPECT_EQ(s["status"]["outcome"], "non_finite");
  EXPECT_EQ(s["status"]["nonfinite_states"], 1);
  EXPECT_FALSE(s["passed"].get<bool>());
  // every row of the partial log is finite: the log stops at the last tick before
  const std::string partial = read_file(out_ / "log.partial.csv");
  EXPECT_EQ(partial.find("nan"), std::string::npos);
  EXPECT_EQ(partial.find("inf"), std::string::npos);
  EXPECT_EQ(listing(), "log.csv log.partial.csv summary.json summary.partial.json ");
}

TEST_F(RunCommand, SigintAndSigtermStopTheRunCleanly) {
  for (const char* signal : {"INT", "TERM"}) {
    fs::remove_all(out_);
    ASSERT_EQ(run("case1 --set duration=1").exit_code, 0);
    const std::string log = read_file(out_ / "log.csv");
    // a long run, signalled once its log has started
    const std::string command =
        "(" + shell_quote(UVMS_APP_PATH) + " run case1 --quiet --set duration=100000 --out " +
        shell_quote(out_.string()) + " > /dev/null 2> " + shell_quote((dir_ / "err.txt").string()) +
        " & pid=$!; n=0; " + "while [ ! -s " + shell_quote(out_.string()) +
        "/.log.csv.$pid.tmp ] && [ $n -lt 400 ]; do sleep 0.05; n=$((n + 1)); done; " +
        "sleep 0.3; kill -" + signal + " $pid; wait $pid; echo $? > " +
        shell_quote((dir_ / "rc.txt").string()) + ")";
    ASSERT_EQ(std::system(command.c_str()), 0);
    const int rc = std::stoi(read_file(dir_ / "rc.txt"));
    EXPECT_EQ(rc, 128 + (std::string(signal) == "INT" ? 2 : 15)) << signal;
    EXPECT_NE(read_file(dir_ / "err.txt").find("interrupted at t = "), std::string::npos);
    EXPECT_EQ(read_file(out_ / "log.csv"), log) << signal;
    const json s = json::parse(read_file(out_ / "summary.partial.json"));
    EXPECT_EQ(s["status"]["outcome"], "interrupted");
    const double t_stop = s["status"]["t_stop_s"].get<double>();
    EXPECT_GT(t_stop, 0.0);
    EXPECT_LT(t_stop, 100000.0);
    EXPECT_EQ(s["rows"].get<int>(), static_cast<int>(std::floor(t_stop / 0.05 + 1e-9)) + 1);
    // the partial log ends at a complete row: its lines are the summary's rows plus the header
    const std::string partial = read_file(out_ / "log.partial.csv");
    EXPECT_EQ(std::count(partial.begin(), partial.end(), '\n'), s["rows"].get<int>() + 1);
    EXPECT_EQ(listing(), "log.csv log.partial.csv summary.json summary.partial.json ") << signal;
  }
}

TEST_F(RunCommand, ACompletedRunReplacesThePreviousOne) {
  ASSERT_EQ(run("case1 --set duration=1").exit_code, 0);
  const test::RunResult r = run("case1 --set duration=2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json s = json::parse(read_file(out_ / "summary.json"));
  EXPECT_EQ(s["status"]["outcome"], "completed");
  EXPECT_EQ(s["rows"].get<int>(), 41);
  const std::string log = read_file(out_ / "log.csv");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 42);
  EXPECT_EQ(listing(), "log.csv summary.json ");
}

TEST_F(RunCommand, ADeprecatedKeyRunsWithAWarningEvenWhenQuiet) {
  const test::RunResult r = run("case1 --set duration=0.5 --set actuators.dead_band=zero");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("uvms run: warning: --set: actuators.dead_band: deprecated"),
            std::string::npos)
      << r.err;
  const json s = json::parse(read_file(out_ / "summary.json"));
  EXPECT_EQ(s["settings"]["controller"]["dead_band"], "zero");
  // the file's own key gives no warning
  const test::RunResult clean = run("case1 --set duration=0.5 --set controller.dead_band=zero");
  ASSERT_EQ(clean.exit_code, 0) << clean.err;
  EXPECT_EQ(clean.err.find("warning"), std::string::npos) << clean.err;
  EXPECT_EQ(read_file(out_ / "summary.json").find("\"dead_band\": \"zero\""),
            read_file(out_ / "summary.json").find("\"dead_band\""));
}

}  // namespace
}  // namespace uvms
