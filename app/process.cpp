// Other programs the tool runs (process.hpp).
#include "process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace uvms::app {
namespace {

std::vector<char*> argv_of(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  return argv;
}

}  // namespace

int run_process(const std::vector<std::string>& args, bool quiet) {
  std::vector<char*> argv = argv_of(args);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void exec_process(const std::vector<std::string>& args) {
  std::vector<char*> argv = argv_of(args);
  ::execvp(argv[0], argv.data());
  throw std::runtime_error("cannot run " + args[0] + ": " + std::strerror(errno));
}

std::string find_python(const std::vector<std::string>& fallbacks, const std::string& check,
                        std::string& tried) {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("UVMS_PYTHON"); env && *env) candidates.emplace_back(env);
  candidates.insert(candidates.end(), fallbacks.begin(), fallbacks.end());
  tried.clear();
  for (const std::string& python : candidates) {
    if (run_process({python, "-c", check}, true) == 0) return python;
    tried += (tried.empty() ? "" : ", ") + python;
  }
  return {};
}

}  // namespace uvms::app
