// The models every physics test runs on.
#include "test_models.hpp"

#include <random>

#include "test_util.hpp"
#include "uvms/io/model_io.hpp"
#include "uvms/math/rotation.hpp"

namespace uvms::test {

State reference_state(const Model& model) {
  State s(model);
  s.phi = model.reference_angles;
  return s;
}

Model load_test_model(const std::string& name) {
  if (name == "paper_uvms") return default_model();
  if (name == "bluerov2_heavy_alpha5") return load_model(name);  // built in, from models/
  if (name.starts_with("fossen:")) return fossen_form(load_test_model(name.substr(7)), 1400);
  return load_model(std::string(UVMS_TEST_MODELS_DIR) + "/" + name + ".yaml");
}

std::vector<std::string> test_model_names() {
  return {"paper_uvms", "single_arm_5dof", "three_arms", "bluerov2_heavy_alpha5"};
}

std::vector<std::string> fossen_model_names() {
  return {"fossen:paper_uvms", "fossen:single_arm_5dof"};
}

Model fossen_form(Model model, unsigned seed) {
  std::mt19937 rng(seed);
  const auto random_matrix = [&rng](double scale) {
    Mat6 A;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) A(i, j) = uniform(rng, -scale, scale);
    }
    return A;
  };
  for (Body& body : model.bodies) {
    // √m on the linear axes, √(trace I / 3) on the angular: S A S has the units of a 6 × 6
    // inertia whatever A's entries
    Vec6 root;
    root.head<3>().setConstant(std::sqrt(body.mass));
    root.tail<3>().setConstant(std::sqrt(body.inertia.trace() / 3.0));
    const auto scaled = [&root](const Mat6& A) {
      return Mat6(root.asDiagonal() * A * root.asDiagonal());
    };
    FossenHydrodynamics& h = body.fossen;
    h.origin_xyz = body.com + random_vec3(rng, 0.06);
    h.origin_R = random_quaternion(rng).toRotationMatrix();
    const Mat6 B = random_matrix(1.0);
    h.added_mass = scaled(B * B.transpose() / 6.0 + 0.2 * Mat6::Identity());
    h.added_mass = 0.5 * (h.added_mass + h.added_mass.transpose()).eval();
    // linear: symmetric part C Cᵀ/6 + 0.1 E (positive definite) plus a skew part
    const Mat6 C = random_matrix(1.0), K = random_matrix(0.5);
    h.linear_damping = scaled(C * C.transpose() / 6.0 + 0.1 * Mat6::Identity() + K - K.transpose());
    // quadratic: a positive diagonal and couplings of at most 5 % of the smaller diagonal entry,
    // so that ν · D_q (|ν| ∘ ν) ≥ 0 for every ν (docs/physics.md)
    Mat6 Dq = Mat6::Zero();
    for (int i = 0; i < 6; ++i) Dq(i, i) = root[i] * root[i] * uniform(rng, 2.0, 8.0);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (i != j) Dq(i, j) = 0.05 * std::min(Dq(i, i), Dq(j, j)) * uniform(rng, -1.0, 1.0);
      }
    }
    h.quadratic_damping = Dq;
    body.hydro_form = HydroForm::kFossen;
    body.added_mass.setZero();
    body.added_inertia.setZero();
    body.drag_coefficients.setZero();
  }
  validate(model);
  return model;
}

Model strip_as_fossen(Model model) {
  for (Body& body : model.bodies) {
    FossenHydrodynamics& h = body.fossen;
    h = FossenHydrodynamics{};
    h.origin_xyz = body.com;
    h.added_mass.topLeftCorner<3, 3>() = body.added_mass;
    h.added_mass.bottomRightCorner<3, 3>() = body.added_inertia;
    body.hydro_form = HydroForm::kFossen;
    body.added_mass.setZero();
    body.added_inertia.setZero();
    body.drag_coefficients.setZero();
  }
  validate(model);
  return model;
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
