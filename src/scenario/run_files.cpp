// The files of one run, written under temporary names and renamed into place
// (include/uvms/scenario/run_files.hpp).
#include "uvms/scenario/run_files.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace uvms {

namespace fs = std::filesystem;

RunFiles::RunFiles(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) {
    throw std::runtime_error("cannot make the output folder " + dir_ + ": " +
                             (ec ? ec.message() : "a file of that name is in the way"));
  }
  const std::string pid = std::to_string(::getpid());
  log_temp_ = (fs::path(dir_) / (".log.csv." + pid + ".tmp")).string();
  summary_temp_ = (fs::path(dir_) / (".summary.json." + pid + ".tmp")).string();
}

RunFiles::~RunFiles() {
  if (done_) return;
  std::remove(log_temp_.c_str());
  std::remove(summary_temp_.c_str());
}

std::string RunFiles::log_path(bool partial) const {
  return (fs::path(dir_) / (partial ? "log.partial.csv" : "log.csv")).string();
}

std::string RunFiles::summary_path(bool partial) const {
  return (fs::path(dir_) / (partial ? "summary.partial.json" : "summary.json")).string();
}

void RunFiles::commit(const std::string& summary_json, bool partial) {
  {
    std::ofstream out(summary_temp_, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw std::runtime_error("cannot write " + summary_path(partial) + ": " +
                               std::strerror(errno));
    }
    out << summary_json;
    out.flush();
    if (!out) throw std::runtime_error("error while writing " + summary_path(partial));
  }
  if (std::rename(log_temp_.c_str(), log_path(partial).c_str()) != 0) {
    throw std::runtime_error("cannot move the log into place as " + log_path(partial) + ": " +
                             std::strerror(errno));
  }
  done_ = true;  // the log is in place: from here its temporary name is gone
  if (std::rename(summary_temp_.c_str(), summary_path(partial).c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(summary_temp_.c_str());
    throw std::runtime_error("cannot move the summary into place as " + summary_path(partial) +
                             ": " + why);
  }
}

}  // namespace uvms
