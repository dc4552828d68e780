#pragma once
/// \file
/// Kinematics of the vehicle-manipulator tree (eq. 1-3, 6-7).
///
/// Every function here checks its arguments in every build type and throws
/// std::invalid_argument, naming the function, the argument, the size given and the size needed,
/// if data does not fit the model (Model::check) or an argument has the wrong size.

#include <Eigen/Core>

#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"

namespace uvms {

/// Body poses in Σ_I: ^I R_i, frame origins p_i, centres of mass r_i and of buoyancy (and the
/// three relative to r_0, formed so: BodyData), joint axes k_i, the joint motion subspaces about
/// r_0 and every arm's end-tip pose
/// (p_e = p_n + R_n tip of the arm's last link; the end-tip attitude is the last link's frame).
/// Reads state.phi (njoints) and the base pose; throws for a wrong size of state.phi.
void forward_kinematics(const Model& model, Data& data, const State& state);

/// Body velocities (eq. 6-7): ω_i, the CoM velocity ṙ_i and the frame-origin velocity, from
/// ζ = [ṙ_0; ω_0; φ̇]. Needs forward_kinematics. Throws for a wrong size of state.zeta (nv).
void forward_velocities(const Model& model, Data& data, const State& state);

/// The end-tip Jacobians of eq. 3, ν_e = A ν_0 + B φ̇^*, for arm `arm`:
/// A = [[E₃, −(p̃_e − r̃_0)], [0, E₃]] (6 × 6) and B = [b_1 … b_n] (6 × n_arm) with
/// b_i = [k_i × (p_e − p_i); k_i]. Needs forward_kinematics. Throws for an arm index outside
/// [0, narms) or a B that is not 6 × the arm's njoints.
void arm_jacobians(const Model& model, const Data& data, int arm, Eigen::Ref<Mat6> A,
                   Eigen::Ref<Eigen::MatrixXd> B);

}  // namespace uvms
