#pragma once
/// \file
/// Argument checks at the entry of every public algorithm, in every build type (house style
/// "Errors"; Pinocchio's PINOCCHIO_CHECK_ARGUMENT_SIZE and model.check(data)). Private to the
/// library. Each check is a compare and a branch that is never taken; the message is built out of
/// line, only when a check fails, so that the checks allocate nothing. The entry points check
/// once and then call their stages unchecked (the `unchecked.hpp` of each area).
///
/// Every failure throws std::invalid_argument whose message names the function, the argument,
/// the size given and the size needed:
///   "forward_dynamics: u has 11 entries, the model needs nv = 12".

#include <Eigen/Core>

#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"

namespace uvms::detail {

/// Throws "FUNCTION: ARGUMENT has GIVEN UNIT, WHOSE needs NAME = EXPECTED".
[[noreturn, gnu::cold, gnu::noinline]] void throw_size_mismatch(
    const char* function, const char* argument, Eigen::Index given, const char* unit,
    const char* whose, const char* name, Eigen::Index expected);

/// Throws "FUNCTION: ARGUMENT = GIVEN is out of range, the model has NAME = COUNT".
[[noreturn, gnu::cold, gnu::noinline]] void throw_index_out_of_range(const char* function,
                                                                     const char* argument,
                                                                     Eigen::Index given,
                                                                     const char* name,
                                                                     Eigen::Index count);

/// Throws "FUNCTION: data does not fit the model: WHAT DIFFERS; build a new Data(model)".
[[noreturn, gnu::cold, gnu::noinline]] void throw_data_mismatch(const char* function,
                                                                const Model& model,
                                                                const Data& data);

/// `argument` must have `expected` entries (or rows, columns: `unit`), the model's `name` (nv,
/// njoints, ...), or that of `whose` ("the workspace", ...).
inline void check_size(const char* function, const char* argument, Eigen::Index given,
                       const char* name, Eigen::Index expected, const char* whose = "the model",
                       const char* unit = "entries") {
  if (given != expected) [[unlikely]] {
    throw_size_mismatch(function, argument, given, unit, whose, name, expected);
  }
}

/// 0 ≤ `given` < `count`, the model's `name` (narms, ...).
inline void check_index(const char* function, const char* argument, Eigen::Index given,
                        const char* name, Eigen::Index count) {
  if (given < 0 || given >= count) [[unlikely]] {
    throw_index_out_of_range(function, argument, given, name, count);
  }
}

/// The Data must fit the model (Model::check).
inline void check_data(const char* function, const Model& model, const Data& data) {
  if (!model.check(data)) [[unlikely]] {
    throw_data_mismatch(function, model, data);
  }
}

/// state.phi has njoints entries and state.zeta nv.
inline void check_state(const char* function, const Model& model, const State& state) {
  check_size(function, "state.phi", state.phi.size(), "njoints", model.njoints());
  check_size(function, "state.zeta", state.zeta.size(), "nv", model.nv());
}

/// check_data and check_state.
inline void check_data_and_state(const char* function, const Model& model, const Data& data,
                                 const State& state) {
  check_data(function, model, data);
  check_state(function, model, state);
}

}  // namespace uvms::detail
