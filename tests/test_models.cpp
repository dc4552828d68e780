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

std::string chain_model_yaml(int njoints) {
  std::string text = R"(name: chain
environment:
  fluid_density: 1000.0
  gravity: [0.0, 0.0, 9.81]
vehicle:
  mass: 50.0
  inertia: [2.0, 3.0, 4.0]
  volume: 0.05
  center_of_buoyancy: [0.0, 0.0, -0.02]
  added_mass: [5.0, 10.0, 15.0]
  added_inertia: [0.5, 0.5, 0.5]
  box: [1.0, 0.6, 0.4]
  drag_coefficient: [1.0, 1.0, 1.0]
thrusters: []
arms:
  - name: chain
    joints:
)";
  for (int k = 0; k < njoints; ++k) {
    const std::string z = k == 0 ? "0.0" : "0.1";
    text += "      - name: j" + std::to_string(k) + "\n";
    text += "        origin: {xyz: [0.0, 0.0, " + z + "], rpy: [0.3, -0.2, 0.1]}\n";
    text += "        axis: [0.0, 0.6, 0.8]\n";
    text += "        servo: {torque_limit: 10.0, speed_limit: 1.0}\n";
    text += R"(        link:
          mass: 0.2
          inertia: [2.0e-4, 2.0e-4, 1.0e-4]
          com: [0.0, 0.0, 0.05]
          volume: 1.0e-4
          center_of_buoyancy: [0.0, 0.0, 0.05]
          added_mass: [0.01, 0.01, 0.001]
          added_inertia: [1.0e-5, 1.0e-5, 1.0e-6]
          drag_coefficient: 1.0
          diameter: 0.03
          tip: [0.0, 0.0, 0.1]
)";
  }
  return text;
}

Model vehicle_in_ideal_fluid() {
  Model model = load_test_model("paper_uvms");
  model.bodies.resize(1);
  model.joints.clear();
  model.arms.clear();
  model.reference_angles.resize(0);
  model.effects.drag = model.effects.gravity = model.effects.buoyancy = false;
  return model;
}

}  // namespace uvms::test
