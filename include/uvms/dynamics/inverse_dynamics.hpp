#pragma once
/// \file
/// Inverse dynamics (eq. 13) by recursive Newton-Euler over the tree, with the per-body
/// Kirchhoff equations of design §3 in Σ_I (added mass inside, Munk moment included), with
/// ṙ_r,i = ṙ_i − v_c the CoM's velocity relative to the water (v_c = model.environment.current,
/// uniform and constant; docs/physics.md, "Water current"):
///   F_i = M_T r̈_i + ω_i × (M_T ṙ_r,i) − M_T (ω_i × ṙ_r,i),
///   N_i = I_T ω̇_i + ω_i × (I_T ω_i) + ṙ_r,i × (M_T ṙ_r,i),
/// minus drag, gravity and buoyancy. Base rows: u_0 = [f_0; τ_0], τ_0 about r_0, Σ_I.
///
/// Every function here checks its arguments in every build type and throws
/// std::invalid_argument if data does not fit the model (Model::check), state.phi has not
/// njoints entries, state.zeta or zeta_dot not nv; the message names the function, the argument,
/// the size given and the size needed.

#include <Eigen/Core>

#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"

namespace uvms {

/// u = M(q) ζ̇ + N(q, ζ) ζ + f_D for the given ζ̇ (size nv); result in data.tau.
/// Runs forward_kinematics, forward_velocities, body_inertias and external_forces itself.
const Eigen::VectorXd& inverse_dynamics(const Model& model, Data& data, const State& state,
                                        const Eigen::Ref<const Eigen::VectorXd>& zeta_dot);

/// The recursive pass alone, on the kinematics, inertias and external forces already in data.
/// With include_external = false it is M ζ̇ + N ζ (no drag, gravity, buoyancy).
void rnea_pass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& zeta_dot,
               bool include_external = true);

/// The same pass at ζ̇ = 0, the bias N(q, ζ) ζ + f_D, into data.bias (data.tau is left alone).
void bias_pass(const Model& model, Data& data);

}  // namespace uvms
