#pragma once
/// \file
/// State files (JSON) for `uvms dynamics --state` (design §8; the format is in
/// docs/model_format.md, "State files").
///
/// ```json
/// {"base_position": [0, 0, 0], "base_rpy_deg": [0, 0, 10],
///  "joint_angles_deg": [0, -100, 100, 0, 100, -100], "joint_velocities": [0, 0, 0, 0, 0, 0],
///  "base_velocity": [0, 0, 0, 0, 0, 0], "u": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}
/// ```

#include <Eigen/Core>
#include <string>
#include <string_view>

#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"

namespace uvms {

/// Parses a state from JSON text for `model`. Keys: `base_position` [3] (m, Σ_I); exactly one of
/// `base_quaternion` [w, x, y, z] (unit within 1e-6, then normalised), `base_rpy` [3] (rad) or
/// `base_rpy_deg` [3] (^I R_0 = Rz(yaw) Ry(pitch) Rx(roll)); exactly one of `joint_angles` or
/// `joint_angles_deg` [njoints]; `joint_velocities` [njoints] (rad/s); `base_velocity` [6]
/// ([ṙ_0; ω_0] in Σ_I, m/s and rad/s); optional `u` [6 + njoints] (base wrench in Σ_I and joint
/// torques). If `u_out` is not null it receives `u`, or zeros when the file has none. `source`
/// names the text in messages. Throws InputError naming source, key and line for syntax errors,
/// missing, unknown or duplicate keys, wrong sizes, non-numbers, non-finite values and numbers
/// beyond 1e12 in magnitude.
State parse_state(std::string_view json_text, const std::string& source, const Model& model,
                  Eigen::VectorXd* u_out = nullptr);

/// Reads a state file (see parse_state()); throws InputError if the file cannot be read.
State load_state(const std::string& path, const Model& model, Eigen::VectorXd* u_out = nullptr);

/// Parses an input u for `model` from JSON text (`uvms dynamics --u`): an array of nv numbers, or
/// an object whose one key `u` holds it. Numbers must be finite and at most 1e12 in magnitude
/// (as in state files). Throws InputError naming `source`, the key and the line.
Eigen::VectorXd parse_input(std::string_view json_text, const std::string& source,
                            const Model& model);

/// Reads a u file (see parse_input()); throws InputError if the file cannot be read (only
/// regular files of at most 4 MiB are).
Eigen::VectorXd load_input(const std::string& path, const Model& model);

}  // namespace uvms
