#pragma once
// What the fuzzers share: an input is fine when it loads or ends in one InputError (the loaders'
// only exception for bad input); any other exception, a crash, a sanitizer report, a hang or a
// leak is a finding.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "uvms/model/error.hpp"

namespace uvms::fuzz {

/// The fuzzer's bytes as text.
inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs `load`, accepting an InputError; every other exception escapes to libFuzzer, which
/// reports it as a crash (an uncaught exception aborts).
template <class Load>
void accept_input_errors(Load&& load) {
  try {
    load();
  } catch (const InputError&) {
  }
}

}  // namespace uvms::fuzz
