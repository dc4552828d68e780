// The stages that every dynamics entry point runs first (unchecked.hpp).
#include "unchecked.hpp"

namespace uvms {

void detail::body_stages(const Model& model, Data& data, const State& state) {
  poses_and_velocities(model, data, state);
  body_inertias(model, data);
  external_forces(model, data);
}

}  // namespace uvms
