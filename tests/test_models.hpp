#pragma once
// The models every physics test runs on: the paper's robot and the variants in tests/models/.

#include <string>
#include <vector>

#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"

namespace uvms::test {

/// "paper_uvms" is the built-in default model; "fossen:NAME" is model NAME in Fossen's form
/// (fossen_form(NAME, seed)); any other name loads tests/models/NAME.yaml. Throws InputError if
/// the model is missing or invalid.
Model load_test_model(const std::string& name);

/// The model at rest in its reference configuration (the case 1 start for the paper's robot).
State reference_state(const Model& model);

/// {"paper_uvms", "single_arm_5dof", "three_arms", "bluerov2_heavy_alpha5"}: the physics tests run
/// on each.
std::vector<std::string> test_model_names();

/// {"fossen:paper_uvms", "fossen:single_arm_5dof"}: the physics tests on Fossen-form bodies.
std::vector<std::string> fossen_model_names();

/// `model` with every body (vehicle and links) in Fossen's form, from a generator seeded with
/// `seed`: a random symmetric positive definite 6 × 6 added mass with couplings between every
/// pair of axes (of the order of the body's mass and inertia), about a random reference point
/// (within 0.1 m of the CoM) in random axes; a full linear damping (a positive definite
/// symmetric part plus a skew part) and a diagonally dominant quadratic damping, so that both
/// dissipate; the paper's added mass and drag coefficients zero.
Model fossen_form(Model model, unsigned seed);

/// `model` with every body in Fossen's form, with the matrices that are its strip form's own:
/// M_A = blockdiag(M_a, I_a) about the CoM in the body axes, and zero damping (so the same
/// dynamics with drag off).
Model strip_as_fossen(Model model);

/// Model file text (YAML) of a vehicle with one arm of `njoints` joints in a chain, each joint
/// frame turned from the last so that the chain is not planar: for the tests whose depth of
/// nesting follows the model (a 2000-joint chain nests 2000 bodies in MJCF).
std::string chain_model_yaml(int njoints);

/// The paper's vehicle alone (no arms) in ideal fluid: added mass on, drag, gravity and buoyancy
/// off (the single-body tests of Kirchhoff's equations).
Model vehicle_in_ideal_fluid();

}  // namespace uvms::test
