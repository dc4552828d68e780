#pragma once
/// \file
/// The external-forces stage without its argument checks, for the library's entry points that
/// have checked their arguments once already (src/model/argument_checks.hpp).

#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"

namespace uvms::detail {

/// external_forces (uvms/hydrodynamics/external_forces.hpp), unchecked.
void external_forces(const Model& model, Data& data);

}  // namespace uvms::detail
