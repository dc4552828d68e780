// InputError: the one exception type for bad input (design §8).
#include "uvms/model/error.hpp"

#include <utility>

namespace uvms {

namespace {

// "FILE:LINE: KEY: what", leaving out ":LINE" when the line is unknown and "KEY: " when empty.
std::string format_message(const std::string& file, int line, const std::string& key,
                           const std::string& what) {
  std::string message = file;
  if (line > 0) {
    message += ':';
    message += std::to_string(line);
  }
  message += ": ";
  if (!key.empty()) message += key + ": ";
  message += what;
  return message;
}

}  // namespace

InputError::InputError(std::string file, int line, std::string key, const std::string& what)
    : std::runtime_error(format_message(file, line, key, what)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

}  // namespace uvms
