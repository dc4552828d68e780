// Reading a whole input file for the loaders (src/io/text_file.hpp).
#include "text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "uvms/model/error.hpp"

namespace uvms::detail {

namespace {

// what a file of this mode is, for "is X, not a model file"
const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// closes the descriptor on every way out
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string read_text_file(const std::string& path, const std::string& what,
                           const std::string& hint) {
  if (path.empty()) throw InputError("''", 0, "", "the " + what + "'s name is empty");
  // non-blocking open: a FIFO with no writer must not hang before fstat can refuse it
  const Fd file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) {
    const int err = errno;
    throw InputError(
        path, 0, "",
        "cannot read the " + what + " (" + std::strerror(err) + ")" + (err == ENOENT ? hint : ""));
  }
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) {
    throw InputError(path, 0, "", "cannot read the " + what + " (" + std::strerror(errno) + ")");
  }
  if (!S_ISREG(st.st_mode)) {
    throw InputError(path, 0, "",
                     std::string("is ") + kind_of(st.st_mode) + ", not a " + what +
                         " (only regular files are read)");
  }
  const std::string limit = std::to_string(kMaxInputFileBytes >> 20) + " MiB";
  if (static_cast<std::size_t>(st.st_size) > kMaxInputFileBytes) {
    throw InputError(path, 0, "",
                     "the " + what + " is " + std::to_string(st.st_size) +
                         " bytes, larger than the limit of " + limit);
  }

  // read to the end, still bounded: the file may grow while it is read
  std::string text;
  text.resize(static_cast<std::size_t>(st.st_size) + 1);
  std::size_t size = 0;
  while (true) {
    if (size == text.size()) {
      if (text.size() > kMaxInputFileBytes) {
        throw InputError(path, 0, "",
                         "the " + what + " grew past the limit of " + limit + " while read");
      }
      text.resize(std::min(2 * text.size(), kMaxInputFileBytes + 1));
    }
    const ssize_t n = ::read(file.fd, text.data() + size, text.size() - size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      throw InputError(path, 0, "",
                       "error while reading the " + what + " (" + std::strerror(errno) + ")");
    }
    if (n == 0) break;
    size += static_cast<std::size_t>(n);
  }
  text.resize(size);
  return text;
}

}  // namespace uvms::detail
