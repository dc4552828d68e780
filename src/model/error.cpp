// InputError: the one exception type for bad input (design §8).
#include "uvms/model/error.hpp"

#include <utility>

#include "checks.hpp"

namespace uvms {

namespace {

constexpr std::size_t kMaxFileShown = 200;  // bytes of a file name shown in a message
constexpr std::size_t kMaxKeyShown = 60;    // bytes of a key path (a key comes from the input)

// "FILE:LINE: KEY: what", leaving out ":LINE" when the line is unknown and "KEY: " when empty.
std::string format_message(const std::string& file, int line, const std::string& key,
                           const std::string& what) {
  std::string message = detail::shortened(file, kMaxFileShown);
  if (line > 0) {
    message += ':';
    message += std::to_string(line);
  }
  message += ": ";
  if (!key.empty()) message += detail::shortened(key, kMaxKeyShown) + ": ";
  message += what;
  return message;
}

}  // namespace

namespace detail {

std::string shortened(std::string_view text, std::size_t max) {
  std::string out;
  for (char c : text.substr(0, max)) {
    out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
  }
  if (text.size() > max) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

}  // namespace detail

InputError::InputError(std::string file, int line, std::string key, const std::string& what)
    : std::runtime_error(format_message(file, line, key, what)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      reason_(what) {}

}  // namespace uvms
