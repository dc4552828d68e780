// libFuzzer harness: the state file (JSON text → State and u) for the paper's model.
#include <Eigen/Core>

#include "fuzz_common.hpp"
#include "uvms/io/model_io.hpp"
#include "uvms/io/state_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const uvms::Model model = uvms::default_model();
  Eigen::VectorXd u;
  uvms::fuzz::accept_input_errors(
      [&] { uvms::parse_state(uvms::fuzz::text_of(data, size), "fuzz", model, &u); });
  return 0;
}
