#pragma once
/// \file
/// Loading model files (YAML, design §1-2 and §8; the schema is docs/model_format.md and the
/// commented default model models/paper_uvms.yaml).

#include <string>
#include <string_view>
#include <vector>

#include "uvms/model/model.hpp"

namespace uvms {

/// Parses a model from YAML text. `source` names the text in error messages (a file path, or
/// `<builtin:paper_uvms>`). Throws InputError naming source, key and line for every kind of bad
/// input: syntax errors, missing or unknown keys, wrong sizes, non-numbers, NaN/inf, non-positive
/// masses, inertias or volumes, inertias or added-mass matrices not symmetric positive
/// (semi)definite, non-unit axes, bad thrust curves, duplicate names.
Model parse_model(std::string_view yaml_text, const std::string& source);

/// Loads a model from a file, or a built-in model by name (see builtin_model_names()).
/// Throws InputError if the file cannot be read or the model is invalid.
Model load_model(const std::string& path_or_name);

/// The paper's robot (models/paper_uvms.yaml, embedded in the library at build time).
Model default_model();

/// Names accepted by load_model() without a file: `paper_uvms` (also `default`).
std::vector<std::string> builtin_model_names();

/// The embedded YAML text of a built-in model; throws InputError for an unknown name.
std::string_view builtin_model_text(const std::string& name);

}  // namespace uvms
