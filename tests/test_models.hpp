#pragma once
// The models every physics test runs on: the paper's robot and the variants in tests/models/.

#include <string>
#include <vector>

#include "uvms/model/model.hpp"

namespace uvms::test {

/// "paper_uvms" is the built-in default model; any other name loads
/// tests/models/NAME.yaml. Throws InputError if the model is missing or invalid.
Model load_test_model(const std::string& name);

/// {"paper_uvms", "single_arm_5dof", "three_arms"}.
std::vector<std::string> test_model_names();

/// Model file text (YAML) of a vehicle with one arm of `njoints` joints in a chain, each joint
/// frame turned from the last so that the chain is not planar: for the tests whose depth of
/// nesting follows the model (a 2000-joint chain nests 2000 bodies in MJCF).
std::string chain_model_yaml(int njoints);

/// The paper's vehicle alone (no arms) in ideal fluid: added mass on, drag, gravity and buoyancy
/// off (the single-body tests of Kirchhoff's equations).
Model vehicle_in_ideal_fluid();

}  // namespace uvms::test
