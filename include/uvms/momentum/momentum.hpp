#pragma once
/// \file
/// Momentum of the vehicle-manipulator system with added mass (eq. 4-8).
///
/// Every body i carries M_T,i = m_i E₃ + R_i M_a,i R_iᵀ and I_T,i = R_i (I_i + I_a,i) R_iᵀ about
/// its CoM. The momentum is η = Σ M_T,i ṙ_i and μ = Σ (I_T,i ω_i + r_i × M_T,i ṙ_i), both about the
/// inertial origin, and s = [η; μ] = C ν_0 + D φ̇ (eq. 8).
///
/// Eq. 8 as printed mixes two reference points: c21's −r̃_0 M_T0 has the wrong sign for eq. 5, and
/// c22 and d_2i take the link terms about r_0. The closed forms here are eq. 8 made consistent
/// with eq. 4-5 (about the inertial origin):
///   c11 = Σ M_T,i,                     c12 = −Σ_links M_T,i (r̃_i − r̃_0),
///   c21 = Σ r̃_i M_T,i,                 c22 = Σ I_T,i − Σ_links r̃_i M_T,i (r̃_i − r̃_0),
///   d_1i = Σ_{j≥i} M_T,j k̃_i (r_j − p_i), d_2i = Σ_{j≥i} I_T,j k_i + r̃_j M_T,j k̃_i (r_j − p_i),
/// where j ≥ i runs over link i and its outboard links.
///
/// Every function here throws std::invalid_argument, in every build type, if data does not fit
/// the model (Model::check); the message names the function and what differs.

#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"

namespace uvms {

/// M_T,i and I_T,i of each body (eq. 4-5). Added mass enters only if model.effects.added_mass.
/// Needs forward_kinematics.
void body_inertias(const Model& model, Data& data);

/// C (6 × 6) and D (6 × njoints) of eq. 8 by the closed forms above, into data.C and data.D.
/// Needs forward_kinematics and body_inertias.
void momentum_matrices(const Model& model, Data& data);

/// s = [η; μ] by summing every body's momentum (eq. 4-5), into data.s and returned.
/// Needs forward_kinematics, forward_velocities and body_inertias.
const Vec6& momentum(const Model& model, Data& data);

/// Kinetic energy ½ Σ (ṙ_iᵀ M_T,i ṙ_i + ω_iᵀ I_T,i ω_i) of bodies and entrained fluid, J.
/// Needs forward_velocities and body_inertias.
double kinetic_energy(const Model& model, const Data& data);

}  // namespace uvms
