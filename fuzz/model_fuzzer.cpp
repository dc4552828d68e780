// libFuzzer harness: the model loader (YAML text → Model, then validate()).
#include "fuzz_common.hpp"
#include "uvms/io/model_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  uvms::fuzz::accept_input_errors(
      [&] { uvms::parse_model(uvms::fuzz::text_of(data, size), "fuzz"); });
  return 0;
}
