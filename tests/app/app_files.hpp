#pragma once
// File, directory and shell helpers for the tests that drive the built `uvms` tool
// (UVMS_APP_PATH, defined by tests/CMakeLists.txt when the tool is built).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace uvms::test {

/// `s` as one single-quoted shell word.
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// The whole file, or "" if it cannot be read.
inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

/// A fresh directory under the system's temporary directory, named PREFIX_XXXXXX.
inline std::filesystem::path make_temp_dir(const std::string& prefix) {
  std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "_XXXXXX")).string();
  EXPECT_NE(mkdtemp(pattern.data()), nullptr) << pattern;
  return pattern;
}

/// Removes a directory made by make_temp_dir, ignoring errors; nothing for an empty path.
inline void remove_temp_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!dir.empty()) std::filesystem::remove_all(dir, ec);
}

/// The exit code and the captured output of one run of the tool.
struct RunResult {
  int exit_code = -1;
  std::string out, err;
};

/// `ENV uvms ARGS` (or `ENV EXE ARGS`), its standard output and error captured in files in
/// `dir`. Without the tool built, exit_code stays −1.
inline RunResult run_uvms(const std::filesystem::path& dir, const std::string& args,
                          const std::string& env = "", const std::string& exe = "") {
  RunResult r;
#ifdef UVMS_APP_PATH
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = env + " " + shell_quote(exe.empty() ? UVMS_APP_PATH : exe) + " " +
                              args + " > " + shell_quote(out.string()) + " 2> " +
                              shell_quote(err.string());
  const int status = std::system(command.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
#else
  (void)dir, (void)args, (void)env, (void)exe;
#endif
  return r;
}

}  // namespace uvms::test
