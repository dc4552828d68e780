// InputError: the one exception type for bad input (design §8).
#include "uvms/model/error.hpp"

#include <utility>

namespace uvms {

namespace {

constexpr std::size_t kMaxFileShown = 200;  // bytes of a file name shown in a message
constexpr std::size_t kMaxKeyShown = 60;    // bytes of a key path (a key comes from the input)

// at most `max` bytes of `s`, control characters replaced: a key or name from an input never
// floods a message
std::string shown(const std::string& s, std::size_t max) {
  std::string out;
  for (char c : s.substr(0, max)) {
    out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
  }
  if (s.size() > max) out += "... (" + std::to_string(s.size()) + " bytes)";
  return out;
}

// "FILE:LINE: KEY: what", leaving out ":LINE" when the line is unknown and "KEY: " when empty.
std::string format_message(const std::string& file, int line, const std::string& key,
                           const std::string& what) {
  std::string message = shown(file, kMaxFileShown);
  if (line > 0) {
    message += ':';
    message += std::to_string(line);
  }
  message += ": ";
  if (!key.empty()) message += shown(key, kMaxKeyShown) + ": ";
  message += what;
  return message;
}

}  // namespace

InputError::InputError(std::string file, int line, std::string key, const std::string& what)
    : std::runtime_error(format_message(file, line, key, what)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      reason_(what) {}

}  // namespace uvms
