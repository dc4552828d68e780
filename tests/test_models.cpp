// The models every physics test runs on.
#include "test_models.hpp"

#include "uvms/io/model_io.hpp"

namespace uvms::test {

Model load_test_model(const std::string& name) {
  if (name == "paper_uvms") return default_model();
  return load_model(std::string(UVMS_TEST_MODELS_DIR) + "/" + name + ".yaml");
}

std::vector<std::string> test_model_names() {
  return {"paper_uvms", "single_arm_5dof", "three_arms"};
}

}  // namespace uvms::test
