#pragma once
// Helpers for the bad-input tests: edit one line of a valid text, and check that parsing it
// throws one InputError naming the right source, key and line.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "uvms/model/error.hpp"

namespace uvms::test {

/// 1-based line of the nth occurrence of `what` in `text` (a test failure if absent).
inline int line_of(const std::string& text, const std::string& what, int nth = 1) {
  std::size_t pos = std::string::npos;
  for (int k = 0; k < nth; ++k) {
    pos = text.find(what, pos == std::string::npos ? 0 : pos + 1);
    if (pos == std::string::npos) {
      ADD_FAILURE() << "'" << what << "' not found " << nth << " times";
      return -1;
    }
  }
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}

/// A text with one edit and the line of the edit.
struct Edited {
  std::string text;
  int line;
};

/// `base` with the nth occurrence of `from` replaced by `to`.
inline Edited edit_text(const std::string& base, const std::string& from, const std::string& to,
                        int nth = 1) {
  Edited e{base, line_of(base, from, nth)};
  std::size_t pos = 0;
  for (int k = 0; k < nth; ++k) pos = e.text.find(from, k == 0 ? 0 : pos + 1);
  if (pos != std::string::npos) e.text.replace(pos, from.size(), to);
  return e;
}

/// `parse()` throws InputError from `source` with this key and line, and a message that reads
/// "SOURCE:LINE: KEY: ..." (no LINE when 0, no KEY when empty) and contains `what`.
template <class Parse>
::testing::AssertionResult throws_input_error(Parse&& parse, const std::string& source,
                                              const std::string& key, int line,
                                              const std::string& what) {
  try {
    parse();
  } catch (const InputError& e) {
    std::string prefix = source;
    if (line > 0) prefix += ":" + std::to_string(line);
    prefix += ": ";
    if (!key.empty()) prefix += key + ": ";
    const std::string message = e.what();
    if (e.file() == source && e.key() == key && e.line() == line && message.starts_with(prefix) &&
        message.find(what) != std::string::npos) {
      return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "message '" << message << "' does not start with '"
                                         << prefix << "' or lacks '" << what << "'";
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw another exception: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

}  // namespace uvms::test
