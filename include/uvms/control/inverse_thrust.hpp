#pragma once
/// \file
/// The inverse of a thruster's voltage-to-thrust curve (design §2), the controller's half of the
/// thruster model: the plant turns voltages into thrust by ThrustCurve::thrust, the controller
/// chooses the voltage for a thrust here, and with it what to do with a demand the dead band
/// cannot produce (ControllerSettings::dead_band).

#include "uvms/control/settings.hpp"
#include "uvms/model/model.hpp"

namespace uvms {

/// The voltage that makes `curve` produce `thrust` (N), V: each quadratic branch inverted
/// exactly on its monotone range. A demand beyond [min_thrust, max_thrust] gives ∓max_voltage.
/// A demand inside the dead band's jump, between the reverse edge thrust F₋ = thrust(−dead_band⁻)
/// and the forward edge thrust F₊ = thrust(dead_band⁺), cannot be produced and is rounded by
/// `mode`: kZero gives 0 V; kEdge gives the edge voltage on the demand's side (just beyond the
/// band, so that the curve returns the edge thrust), or 0 V for a demand of exactly 0; kNearest
/// gives whichever of 0 N and the edge thrust on the demand's side is nearer (a tie goes to the
/// edge). NaN gives NaN. Never throws.
double thrust_to_voltage(const ThrustCurve& curve, double thrust,
                         ControllerSettings::DeadBand mode);

}  // namespace uvms
