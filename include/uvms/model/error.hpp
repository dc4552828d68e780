#pragma once
/// \file
/// The one exception type for bad input (design §8, house style "Errors").

#include <stdexcept>
#include <string>

namespace uvms {

/// Bad input in a model, state or scenario file, or in a model built in code. The message names
/// the file, the key (a dotted path such as `arms[0].joints[1].link.mass`) and, where known, the
/// line: `FILE:LINE: KEY: what is wrong`. File names longer than 200 bytes and keys longer than 60
/// are shortened and control characters replaced, so that no input floods a message.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string key, const std::string& what);

  const std::string& file() const { return file_; }
  int line() const { return line_; }  ///< 1-based; 0 when unknown
  const std::string& key() const { return key_; }
  /// What is wrong, without the file, line and key.
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string reason_;
};

}  // namespace uvms
