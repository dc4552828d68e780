#pragma once
/// \file
/// Reading a whole input file for the loaders (private to the library).

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "uvms/model/error.hpp"

namespace uvms::detail {

/// The contents of `path`; throws InputError naming the file if it cannot be read. `what` says
/// what kind of file it is ("model file", "state file"); `hint` is appended to the message.
inline std::string read_text_file(const std::string& path, const std::string& what,
                                  const std::string& hint = "") {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path, 0, "", "is a directory, not a " + what);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path, 0, "",
                     "cannot read the " + what + " (" + std::strerror(errno) + ")" + hint);
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "", "error while reading the " + what);
  return text.str();
}

}  // namespace uvms::detail
