// libFuzzer harness: the scenario loader with overrides. The input is the scenario's YAML text,
// then, after each NUL byte, one `--set KEY=VALUE` override.
#include <string>
#include <vector>

#include "fuzz_common.hpp"
#include "uvms/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input = uvms::fuzz::text_of(data, size);
  const std::size_t nul = input.find('\0');
  const std::string_view text = input.substr(0, nul);
  std::vector<std::string> overrides;
  for (std::size_t at = nul; at != std::string_view::npos && at < input.size();) {
    const std::size_t next = input.find('\0', at + 1);
    overrides.emplace_back(
        input.substr(at + 1, next == std::string_view::npos ? next : next - at - 1));
    at = next;
  }
  uvms::fuzz::accept_input_errors([&] { uvms::parse_scenario(text, "fuzz", overrides); });
  return 0;
}
