// Running a campaign on a pool of threads into its folder (uvms/campaign/sweep.hpp).
#include "uvms/campaign/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

namespace uvms {

SweepResult run_sweep(const Campaign& c, const SweepOptions& opt) {
  CampaignFolder folder(c, opt.out);
  const std::vector<long> todo = folder.todo();
  SweepResult result;
  result.total = folder.total();
  result.done_before = folder.done();
  result.runs_csv = folder.runs_csv();
  result.campaign_json = folder.campaign_json();

  const int jobs =
      std::max(1, opt.jobs > 0 ? opt.jobs : static_cast<int>(std::thread::hardware_concurrency()));
  const bool keep_all = opt.keep_logs == SweepOptions::KeepLogs::kAll;
  std::mutex mutex;  // the folder, the progress and the first error
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  std::atomic<long> next{0};
  const auto start = std::chrono::steady_clock::now();

  auto worker = [&] {
    while (!failed.load() && !(opt.stop && opt.stop->load())) {
      const long k = next++;
      if (k >= static_cast<long>(todo.size())) break;
      try {
        const CampaignRun run = run_campaign_index(c, todo[static_cast<std::size_t>(k)], keep_all);
        std::lock_guard<std::mutex> lock(mutex);
        folder.append(run);
        ++result.done_now;
        if (opt.progress) {
          SweepProgress pr;
          pr.done = folder.done();
          pr.total = folder.total();
          pr.passed = folder.passed();
          pr.done_now = result.done_now;
          pr.seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          opt.progress(pr);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<long>(jobs, static_cast<long>(todo.size())); ++t) {
    pool.emplace_back(worker);
  }
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  const int keep_worst = opt.keep_logs == SweepOptions::KeepLogs::kWorst ? opt.keep_worst : 0;
  result.complete = folder.finish(keep_worst);
  return result;
}

}  // namespace uvms
