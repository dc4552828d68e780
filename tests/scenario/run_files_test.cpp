// A run's files are never lost or mismatched (issue 11): RunFiles writes under temporary names
// and renames into place only on commit; without a commit, or when the commit fails, the
// previous run's files stay as they were and no temporary file is left behind.
#include "uvms/scenario/run_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "app/app_files.hpp"

namespace uvms {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// the names in `dir`, sorted, as one text
std::string listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  std::string out;
  for (const std::string& n : names) out += n + " ";
  return out;
}

// a previous run in `dir`
void previous_run(const fs::path& dir) {
  fs::create_directories(dir);
  write(dir / "log.csv", "old log\n");
  write(dir / "summary.json", "old summary\n");
}

TEST(RunFiles, CommitRenamesBothIntoPlace) {
  const fs::path dir = test::make_temp_dir("uvms_run_files_commit");
  previous_run(dir);
  {
    RunFiles files(dir.string());
    write(files.log_temp(), "new log\n");
    EXPECT_EQ(test::read_file(dir / "log.csv"),
              "old log\n");  // nothing replaced while the run goes on
    files.commit("new summary\n");
  }
  EXPECT_EQ(test::read_file(dir / "log.csv"), "new log\n");
  EXPECT_EQ(test::read_file(dir / "summary.json"), "new summary\n");
  EXPECT_EQ(listing(dir), "log.csv summary.json ");
  fs::remove_all(dir);
}

TEST(RunFiles, APartialRunIsKeptBesideThePreviousOne) {
  const fs::path dir = test::make_temp_dir("uvms_run_files_partial");
  previous_run(dir);
  {
    RunFiles files(dir.string());
    write(files.log_temp(), "partial log\n");
    files.commit("partial summary\n", true);
  }
  EXPECT_EQ(test::read_file(dir / "log.csv"), "old log\n");
  EXPECT_EQ(test::read_file(dir / "summary.json"), "old summary\n");
  EXPECT_EQ(test::read_file(dir / "log.partial.csv"), "partial log\n");
  EXPECT_EQ(test::read_file(dir / "summary.partial.json"), "partial summary\n");
  fs::remove_all(dir);
}

TEST(RunFiles, AFailedRunLeavesThePreviousOneAndNoTemporaryFile) {
  const fs::path dir = test::make_temp_dir("uvms_run_files_failed");
  previous_run(dir);
  // no commit: the run threw
  {
    RunFiles files(dir.string());
    write(files.log_temp(), "half a log\n");
  }
  EXPECT_EQ(listing(dir), "log.csv summary.json ");
  // the summary cannot be written (a folder in the way of its temporary name)
  {
    RunFiles files(dir.string());
    write(files.log_temp(), "new log\n");
    const fs::path blocker = dir / (".summary.json." + std::to_string(::getpid()) + ".tmp");
    fs::create_directory(blocker);
    EXPECT_THROW(files.commit("new summary\n"), std::runtime_error);
    fs::remove(blocker);
  }
  EXPECT_EQ(test::read_file(dir / "log.csv"), "old log\n");
  EXPECT_EQ(test::read_file(dir / "summary.json"), "old summary\n");
  EXPECT_EQ(listing(dir), "log.csv summary.json ");
  fs::remove_all(dir);
}

TEST(RunFiles, AFileInTheWayOfTheFolderIsAnError) {
  const fs::path parent = test::make_temp_dir("uvms_run_files_blocked");
  const fs::path dir = parent / "out";
  write(dir, "a file\n");
  EXPECT_THROW(RunFiles files(dir.string()), std::runtime_error);
  fs::remove_all(parent);
}

}  // namespace
}  // namespace uvms
