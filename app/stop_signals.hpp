#pragma once
// SIGINT and SIGTERM for the commands that run for a while (run, sweep): while a StopSignals
// lives, either signal sets g_stop (which the runner and the sweep look at) and keeps its number
// for the exit code, 128 + N; SIGXFSZ is ignored, so that past a file-size limit a write fails
// (and the command with it, leaving the previous files) instead of killing the process with its
// temporary files left behind.

#include <atomic>
#include <csignal>

namespace uvms::app {

inline std::atomic<bool> g_stop{false};
inline std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

extern "C" inline void on_stop_signal(int signal) {
  g_signal.store(signal);
  g_stop.store(true);
}

// installs the handlers for its scope, then puts the previous ones back
class StopSignals {
 public:
  StopSignals() {
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGXFSZ, &ignore, &old_xfsz_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    sigaction(SIGXFSZ, &old_xfsz_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
  struct sigaction old_xfsz_ {};
};

}  // namespace uvms::app
