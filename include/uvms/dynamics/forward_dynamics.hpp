#pragma once
/// \file
/// Forward dynamics of eq. 13: ζ̇ = M(q)⁻¹ (u − N(q, ζ) ζ − f_D), by two algorithms that
/// cross-check each other (tests/dynamics):
///   - forward_dynamics: the articulated-body algorithm (Featherstone 1983) with every spatial
///     quantity in Σ_I about the vehicle's frame origin r_0, so that no frame transforms are
///     needed between bodies and nothing depends on where the vehicle is. O(n), and it never
///     forms M. The one the plant integrates.
///   - forward_dynamics_crba: the mass matrix by the composite-rigid-body algorithm, the bias by
///     the recursive Newton-Euler pass at ζ̇ = 0, and M's tree LᵀDL factorization. For callers
///     that also want M or the bias.
/// Both include added mass (in the bodies' spatial inertias; its velocity products act on the
/// velocity relative to the water, model.environment.current) and drag, gravity and buoyancy
/// (in the bias).
///
/// Every function here checks its arguments in every build type and throws
/// std::invalid_argument if data does not fit the model (Model::check), state.phi has not
/// njoints entries, state.zeta or u not nv; the message names the function, the argument, the
/// size given and the size needed ("forward_dynamics: u has 11 entries, the model needs
/// nv = 12"). The checks allocate nothing.

#include <Eigen/Core>

#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"

namespace uvms {

/// ζ̇ for input u = [f_0; τ_0; τ_m] (Σ_I, τ_0 about r_0) by articulated bodies; result in
/// data.zeta_dot (all NaN if an articulated inertia is not positive definite). Leaves the
/// kinematics, inertias and forces of the state in data, and each body's articulated inertia,
/// bias wrench and spatial acceleration; leaves data.M, data.L and data.bias alone.
/// Allocates nothing.
const Eigen::VectorXd& forward_dynamics(const Model& model, Data& data, const State& state,
                                        const Eigen::Ref<const Eigen::VectorXd>& u);

/// The articulated-body passes alone, on the kinematics, body inertias and external forces
/// already in data (forward_dynamics without its first three stages); same result and contract.
const Eigen::VectorXd& articulated_bodies(const Model& model, Data& data,
                                          const Eigen::Ref<const Eigen::VectorXd>& u);

/// The same ζ̇ through the mass matrix: leaves M, its tree factor L, the bias N ζ + f_D and
/// all kinematics and forces of the state in data (ζ̇ all NaN if M is not positive definite).
/// Allocates nothing.
const Eigen::VectorXd& forward_dynamics_crba(const Model& model, Data& data, const State& state,
                                             const Eigen::Ref<const Eigen::VectorXd>& u);

}  // namespace uvms
