#pragma once
// forward_kinematics and forward_velocities in one sweep over the links (each link's velocity
// right after its pose), for the dynamics. Internal header.

#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"

namespace uvms::detail {

void poses_and_velocities(const Model& model, Data& data, const State& state);

}  // namespace uvms::detail
