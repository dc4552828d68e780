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

namespace uvms {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("uvms_run_files_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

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
  const fs::path dir = scratch("commit");
  previous_run(dir);
  {
    RunFiles files(dir.string());
    write(files.log_temp(), "new log\n");
    EXPECT_EQ(read(dir / "log.csv"), "old log\n");  // nothing replaced while the run goes on
    files.commit("new summary\n");
  }
  EXPECT_EQ(read(dir / "log.csv"), "new log\n");
  EXPECT_EQ(read(dir / "summary.json"), "new summary\n");
  EXPECT_EQ(listing(dir), "log.csv summary.json ");
  fs::remove_all(dir);
}

TEST(RunFiles, APartialRunIsKeptBesideThePreviousOne) {
  const fs::path dir = scratch("partial");
  previous_run(dir);
  {
    RunFiles files(dir.string());
    write(files.log_temp(), "partial log\n");
    files.commit("partial summary\n", true);
  }
  EXPECT_EQ(read(dir / "log.csv"), "old log\n");
  EXPECT_EQ(read(dir / "summary.json"), "old summary\n");
  EXPECT_EQ(read(dir / "log.partial.csv"), "partial log\n");
  EXPECT_EQ(read(dir / "summary.partial.json"), "partial summary\n");
  fs::remove_all(dir);
}

TEST(RunFiles, AFailedRunLeavesThePreviousOneAndNoTemporaryFile) {
  const fs::path dir = scratch("failed");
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
  EXPECT_EQ(read(dir / "log.csv"), "old log\n");
  EXPECT_EQ(read(dir / "summary.json"), "old summary\n");
  EXPECT_EQ(listing(dir), "log.csv summary.json ");
  fs::remove_all(dir);
}

TEST(RunFiles, AFileInTheWayOfTheFolderIsAnError) {
  const fs::path dir = scratch("blocked");
  write(dir, "a file\n");
  EXPECT_THROW(RunFiles files(dir.string()), std::runtime_error);
  fs::remove(dir);
}

}  // namespace
}  // namespace uvms
