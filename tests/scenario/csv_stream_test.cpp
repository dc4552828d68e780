// log.csv streamed by a writer thread: the same bytes as RunLog::write_csv, through the ring's
// wrap-around and a producer that outruns the writer; errors reported, not lost.
#include "uvms/scenario/csv_stream.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "uvms/io/model_io.hpp"
#include "uvms/scenario/run_log.hpp"
#include "uvms/scenario/runner.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// a file of this process in the temporary directory (ctest runs tests side by side)
std::string temp_path(const std::string& name) {
  const std::string file = "uvms_csv_stream_" + std::to_string(getpid()) + "_" + name;
  return (std::filesystem::temp_directory_path() / file).string();
}

// a log of `rows` rows of awkward numbers: wide ranges, negative zero, NaN, infinities
RunLog synthetic_log(int rows) {
  const Model model = default_model();
  RunLog log(model, JointCommandUnit::kRate, 0.05 * (rows - 1), 0.05);
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (int r = 0; r < rows; ++r) {
    double* row = log.append();
    for (int c = 0; c < log.columns(); ++c) row[c] = normal(rng) * std::pow(10.0, (c % 9) - 4);
    row[0] = 0.05 * r;
    if (r % 7 == 0) row[1] = -0.0;
    if (r % 11 == 0) row[2] = std::numeric_limits<double>::quiet_NaN();
    if (r % 13 == 0) row[3] = -std::numeric_limits<double>::infinity();
  }
  return log;
}

TEST(CsvStream, WritesWhatWriteCsvWrites) {
  // many times the ring, so that it wraps, and pushed as fast as possible, so that the producer
  // has to wait for the writer
  for (const int rows : {1, CsvStream::kBatchRows - 1, CsvStream::kBufferRows + 1, 3000}) {
    const RunLog log = synthetic_log(rows);
    const std::string streamed = temp_path("streamed.csv"), whole = temp_path("whole.csv");
    {
      CsvStream csv(streamed, log.names());
      for (int r = 0; r < log.rows(); ++r) csv.push(log.row(r));
      EXPECT_EQ(csv.rows(), rows);
      csv.finish();
      csv.finish();  // a second call does nothing
    }
    log.write_csv(whole);
    const std::string a = read_file(streamed), b = read_file(whole);
    EXPECT_EQ(a.size(), b.size()) << rows << " rows";
    EXPECT_TRUE(a == b) << rows << " rows";
    std::filesystem::remove(streamed);
    std::filesystem::remove(whole);
  }
}

TEST(CsvStream, TheDestructorFinishesTheFile) {
  const RunLog log = synthetic_log(200);
  const std::string path = temp_path("destructor.csv"), whole = temp_path("destructor_whole.csv");
  {
    CsvStream csv(path, log.names());
    for (int r = 0; r < log.rows(); ++r) csv.push(log.row(r));
  }
  log.write_csv(whole);
  EXPECT_TRUE(read_file(path) == read_file(whole));
  std::filesystem::remove(path);
  std::filesystem::remove(whole);
}

TEST(CsvStream, ABadPathOrNoColumnsIsAnError) {
  EXPECT_THROW(CsvStream("/nonexistent_dir_uvms/log.csv", {"t_s"}), std::runtime_error);
  EXPECT_THROW(CsvStream(temp_path("none.csv"), {}), std::invalid_argument);
}

// a file that takes the header but no more (a file-size limit of 4 KiB): the writer thread's
// error comes out of finish(), and the producer is never left waiting
TEST(CsvStream, AWriteErrorComesOutOfFinish) {
  const RunLog log = synthetic_log(5000);
  const std::string path = temp_path("limited.csv");
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal
  rlimit limited = old;
  limited.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
  bool threw = false;
  {
    CsvStream csv(path, log.names());
    for (int r = 0; r < log.rows(); ++r) csv.push(log.row(r));
    try {
      csv.finish();
    } catch (const std::runtime_error& e) {
      threw = true;
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw);
  std::filesystem::remove(path);
}

// the runner's row callback sees each row once, complete, in order: streamed during a run,
// log.csv equals the returned log's
TEST(CsvStream, FollowsARun) {
  Scenario sc = load_scenario("case1", {"duration=2.0"});
  const std::string path = temp_path("run.csv"), whole = temp_path("run_whole.csv");
  std::unique_ptr<CsvStream> csv;
  int expected_row = 0;
  const RunLog log = run_scenario(sc, {}, [&](const RunLog& l, int row) {
    EXPECT_EQ(row, expected_row++);
    if (!csv) csv = std::make_unique<CsvStream>(path, l.names());
    csv->push(l.row(row));
  });
  ASSERT_TRUE(csv);
  csv->finish();
  EXPECT_EQ(expected_row, log.rows());
  log.write_csv(whole);
  EXPECT_TRUE(read_file(path) == read_file(whole));
  std::filesystem::remove(path);
  std::filesystem::remove(whole);
}

}  // namespace
}  // namespace uvms
