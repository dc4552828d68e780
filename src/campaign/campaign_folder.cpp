// A campaign's folder: its plan, its rows appended whole, its statistics
// (uvms/campaign/campaign_folder.hpp).
#include "uvms/campaign/campaign_folder.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "csv.hpp"
#include "uvms/model/error.hpp"
#include "uvms/scenario/run_files.hpp"

namespace uvms {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

constexpr const char* kRunsFile = "runs.csv";
constexpr const char* kPlanFile = "plan.json";
constexpr const char* kCampaignFile = "campaign.json";

// FNV-1a, 64 bits, of the campaign's definition: a folder's rows belong to one plan
std::string fingerprint(const Campaign& c) {
  std::string text = c.scenario + '\n' + std::to_string(c.seed) + '\n' +
                     std::to_string(c.replicates) + '\n' + std::to_string(c.seed_range) + '\n' +
                     std::to_string(c.first_seed) + '\n' + std::to_string(c.latin_hypercube);
  for (const std::string& o : c.overrides) text += '\n' + o;
  for (const Factor& f : c.factors) {
    text += '\n' + f.key + ':' + std::to_string(static_cast<int>(f.kind));
    for (const std::string& l : f.levels) text += ',' + l;
    for (double x : {f.lo, f.hi, f.mean, f.sd}) text += ',' + std::to_string(x);
  }
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : text) h = (h ^ ch) * 1099511628211ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// `text` into `path` through a temporary file and a rename: the old file or the new, never half
void write_whole(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp.string() + ": " + ec.message());
}

// runs.csv as far as it is whole: a last line without its newline (a write cut short) is cut
// off the file
RunsTable read_runs(const fs::path& path) {
  RunsTable t;
  std::ifstream in(path, std::ios::binary);
  if (!in) return t;
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  const std::size_t newline = text.rfind('\n');
  const std::size_t whole = newline == std::string::npos ? 0 : newline + 1;
  if (whole != text.size()) fs::resize_file(path, whole);
  std::istringstream lines(text.substr(0, whole));
  std::string line;
  if (std::getline(lines, line)) t.columns = detail::split_csv(line);
  int number = 1;
  while (std::getline(lines, line)) {
    ++number;
    std::vector<std::string> f = detail::split_csv(line);
    if (f.size() != t.columns.size()) {
      throw InputError(path.string(), number, "",
                       "the row has " + std::to_string(f.size()) + " fields, the header " +
                           std::to_string(t.columns.size()));
    }
    t.rows[std::stol(f[0])] = std::move(f);
  }
  return t;
}

// a run's log.csv and summary.json into DIR/logs/run_<index>/
void keep_log(const std::string& dir, const CampaignRun& run) {
  RunFiles files((fs::path(dir) / "logs" / ("run_" + std::to_string(run.index))).string());
  {
    std::ofstream out(files.log_temp(), std::ios::binary);
    out << run.log_csv;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + files.log_temp());
  }
  files.commit(run.summary_json, !run.completed);
}

}  // namespace

CampaignFolder::CampaignFolder(const Campaign& c, const std::string& dir)
    : campaign_(c), dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) {
    throw std::runtime_error("cannot create the campaign folder " + dir_ +
                             (ec ? ": " + ec.message() : ""));
  }
  // the plan: a folder holds the runs of one campaign definition
  const std::string plan = fingerprint(c);
  const fs::path plan_path = fs::path(dir_) / kPlanFile;
  if (fs::exists(plan_path)) {
    std::ifstream in(plan_path);
    json p;
    try {
      in >> p;
    } catch (const json::exception&) {
      throw InputError(plan_path.string(), 0, "", "is not the JSON a sweep writes");
    }
    if (p.value("fingerprint", "") != plan) {
      throw InputError(dir_, 0, "",
                       "holds the runs of another campaign (" + p.value("campaign", "?") +
                           ", plan " + p.value("fingerprint", "?") + "; this one's is " + plan +
                           "): give another --out, or remove the folder");
    }
  } else {
    write_whole(
        plan_path,
        json({{"campaign", c.source}, {"name", c.name}, {"runs", c.runs()}, {"fingerprint", plan}})
                .dump(2) +
            "\n");
  }
  table_ = read_runs(runs_csv());
  if (!table_.columns.empty()) header_ = detail::csv_line(table_.columns);
  // the `passed` column follows index, the factors, seed, outcome and diverged
  const std::size_t passed_column = 4 + c.factors.size();
  for (const auto& [i, r] : table_.rows) {
    if (i < 0 || i >= c.runs()) {
      throw InputError(runs_csv(), 0, "",
                       "holds run " + std::to_string(i) + ", not one of this campaign's 0 to " +
                           std::to_string(c.runs() - 1));
    }
    passed_ += r.size() > passed_column && r[passed_column] == "1";
  }
}

CampaignFolder::~CampaignFolder() {
  if (fd_ >= 0) ::close(fd_);
}

std::string CampaignFolder::runs_csv() const { return (fs::path(dir_) / kRunsFile).string(); }

std::string CampaignFolder::campaign_json() const {
  return (fs::path(dir_) / kCampaignFile).string();
}

std::vector<long> CampaignFolder::todo() const {
  std::vector<long> out;
  for (long i = 0; i < total(); ++i) {
    if (!table_.rows.count(i)) out.push_back(i);
  }
  return out;
}

void CampaignFolder::append(const CampaignRun& run) {
  const std::string path = runs_csv();
  if (run.index < 0 || run.index >= total()) {
    throw std::invalid_argument("CampaignFolder::append: run " + std::to_string(run.index) +
                                " is not one of the campaign's");
  }
  if (table_.rows.count(run.index)) {
    throw std::invalid_argument("CampaignFolder::append: run " + std::to_string(run.index) +
                                " is in " + path + " already");
  }
  const std::string header = detail::csv_line(run.columns);
  if (!header_.empty() && header != header_) {
    throw InputError(path, 1, "", "its columns are not this campaign's runs' (another scenario?)");
  }
  const auto write = [&](const std::string& text) {
    const char* p = text.data();
    std::size_t left = text.size();
    while (left > 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  };
  if (fd_ < 0) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
    if (header_.empty()) write(header);
    header_ = header;
    table_.columns = run.columns;
  }
  if (!run.log_csv.empty()) keep_log(dir_, run);
  write(run.row);
  std::vector<std::string> fields = detail::split_csv(run.row.substr(0, run.row.size() - 1));
  table_.rows[run.index] = std::move(fields);
  passed_ += run.passed;
}

bool CampaignFolder::finish(int keep_worst) {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  const bool complete = done() == total();
  if (header_.empty()) return complete;  // no row yet: nothing to sort or count
  std::string text = header_;
  for (const auto& [i, r] : table_.rows) text += detail::csv_line(r);
  write_whole(runs_csv(), text);
  std::vector<long> worst;
  write_whole(campaign_json(),
              campaign_statistics(campaign_, table_, std::max(keep_worst, 5), &worst));
  // the worst runs' logs: run again (a run is a function of its index)
  if (keep_worst > 0 && complete) {
    for (std::size_t w = 0; w < worst.size() && static_cast<int>(w) < keep_worst; ++w) {
      keep_log(dir_, run_campaign_index(campaign_, worst[w], true));
    }
  }
  return complete;
}

}  // namespace uvms
