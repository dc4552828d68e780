#pragma once
/// \file
/// The mass matrix M(q) of eq. 13 (added mass included) by the composite-rigid-body algorithm,
/// with every spatial inertia in Σ_I about the vehicle's frame origin r_0 (so that M does not
/// depend on where the vehicle is).

#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"

namespace uvms {

/// data.M (nv × nv, symmetric positive definite). Needs forward_kinematics and body_inertias;
/// leaves the composite inertias (about r_0) in data.bodies[i].I_c. Throws std::invalid_argument,
/// in every build type, if data does not fit the model (Model::check).
const Eigen::MatrixXd& mass_matrix(const Model& model, Data& data);

}  // namespace uvms
