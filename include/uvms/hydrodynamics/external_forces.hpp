#pragma once
/// \file
/// The external forces of eq. 13's f_D on every body: drag (eq. 9-10), gravity and buoyancy
/// (eq. 11-12), as wrenches in Σ_I about the vehicle's frame origin r_0 (its CoM: the point τ_0 is
/// about; BodyData says why not the inertial origin).
///
/// Every function here throws std::invalid_argument, in every build type, if data does not fit
/// the model (Model::check); the message names the function and what differs.

#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"

namespace uvms {

/// Fills data.bodies[i].f_drag, f_grav (gravity m g at the CoM plus buoyancy −ρ V g at the CoB)
/// and f_ext = f_drag + f_grav, honouring model.effects and the model's water current.
/// Needs forward_kinematics and forward_velocities.
void external_forces(const Model& model, Data& data);

/// Σ_i f_ext,i: the resultant of drag, gravity and buoyancy, about the inertial origin (the sum
/// about r_0, [F; N], returned as [F; N + r_0 × F], as the momentum s of eq. 8 is about it).
Vec6 resultant_external_wrench(const Model& model, const Data& data);

/// Drag power Σ (f · v + n · ω) over all bodies, relative to the water; never positive, W.
double drag_power(const Model& model, const Data& data);

}  // namespace uvms
