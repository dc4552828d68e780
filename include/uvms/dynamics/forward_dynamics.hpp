#pragma once
/// \file
/// Forward dynamics of eq. 13: ζ̇ = M(q)⁻¹ (u − N(q, ζ) ζ − f_D), by Cholesky of M.

#include <Eigen/Core>

#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"

namespace uvms {

/// ζ̇ for input u = [f_0; τ_0; τ_m] (Σ_I, τ_0 about r_0); result in data.zeta_dot. Leaves M, its
/// Cholesky factor, the bias N ζ + f_D and all kinematics and forces of the state in data.
const Eigen::VectorXd& forward_dynamics(const Model& model, Data& data, const State& state,
                                        const Eigen::Ref<const Eigen::VectorXd>& u);

}  // namespace uvms
