#pragma once
/// \file
/// Reading a whole input file for the loaders (private to the library). Only regular files are
/// read (a FIFO, a device such as /dev/zero or a directory is refused before anything blocks),
/// and at most kMaxInputFileBytes of them.

#include <cstddef>
#include <string>

namespace uvms::detail {

/// Model, scenario and state files are a few kilobytes; anything larger is refused.
inline constexpr std::size_t kMaxInputFileBytes = 4u << 20;  // 4 MiB

/// The contents of `path`; throws InputError naming the file if it is not a regular file, is
/// larger than kMaxInputFileBytes (the limit is in the message) or cannot be read. `what` says
/// what kind of file it is ("model file", "state file"); `hint` is appended to the message when
/// the file does not exist.
std::string read_text_file(const std::string& path, const std::string& what,
                           const std::string& hint = "");

}  // namespace uvms::detail
