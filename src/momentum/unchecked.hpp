#pragma once
/// \file
/// The momentum stage without its argument checks, for the library's entry points that have
/// checked their arguments once already (src/model/argument_checks.hpp).

#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"

namespace uvms::detail {

/// body_inertias (uvms/momentum/momentum.hpp), unchecked.
void body_inertias(const Model& model, Data& data);

}  // namespace uvms::detail
