#pragma once
/// \file
/// The dynamics' stages without their argument checks, for the library's entry points that have
/// checked their arguments once already (src/model/argument_checks.hpp): forward_dynamics_crba
/// calls the bias and mass-matrix passes, rk_step forward dynamics at every stage.
///
/// Every dynamics entry point (forward_dynamics, forward_dynamics_crba, inverse_dynamics) and the
/// RAC's task measurement start with the same three stages, run by body_stages(); each entry
/// point then runs its own passes on what they left in data.

#include <Eigen/Core>

#include "../hydrodynamics/unchecked.hpp"
#include "../kinematics/poses_and_velocities.hpp"
#include "../momentum/unchecked.hpp"
#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"

namespace uvms::detail {

/// The body stages at `state`, in order: each body's pose and velocity (poses_and_velocities:
/// forward_kinematics and forward_velocities in one sweep, the tips included), its inertia with
/// the added mass (body_inertias), and the external forces on it (external_forces).
void body_stages(const Model& model, Data& data, const State& state);

/// bias_pass (uvms/dynamics/inverse_dynamics.hpp), unchecked.
void bias_pass(const Model& model, Data& data);

/// mass_matrix (uvms/dynamics/mass_matrix.hpp), unchecked.
const Eigen::MatrixXd& mass_matrix(const Model& model, Data& data);

/// forward_dynamics (uvms/dynamics/forward_dynamics.hpp), unchecked.
const Eigen::VectorXd& forward_dynamics(const Model& model, Data& data, const State& state,
                                        const Eigen::Ref<const Eigen::VectorXd>& u);

}  // namespace uvms::detail
