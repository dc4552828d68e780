// The messages of the argument checks, built only when a check fails.
#include "argument_checks.hpp"

#include <stdexcept>
#include <string>

namespace uvms::detail {
namespace {

std::string counts(int nbodies, int njoints, int narms) {
  return std::to_string(nbodies) + " bodies, " + std::to_string(njoints) + " joints, " +
         std::to_string(narms) + " arms";
}

// what differs between the model and the one data was built for, the first difference found
std::string difference(const Model& model, const Data& data) {
  const ModelStructure& s = data.structure;
  if (s.nbodies != model.nbodies() || s.njoints != model.njoints() || s.narms != model.narms()) {
    return "data was built for " + counts(s.nbodies, s.njoints, s.narms) + ", the model has " +
           counts(model.nbodies(), model.njoints(), model.narms());
  }
  for (int i = 0; i < s.nbodies; ++i) {
    if (model.bodies[i].parent != s.parent[i]) {
      return "body " + std::to_string(i) + "'s parent is " +
             std::to_string(model.bodies[i].parent) + ", data was built with " +
             std::to_string(s.parent[i]);
    }
  }
  return "the model's structure changed";
}

}  // namespace

void throw_size_mismatch(const char* function, const char* argument, Eigen::Index given,
                         const char* unit, const char* whose, const char* name,
                         Eigen::Index expected) {
  throw std::invalid_argument(std::string(function) + ": " + argument + " has " +
                              std::to_string(given) + " " + unit + ", " + whose + " needs " + name +
                              " = " + std::to_string(expected));
}

void throw_index_out_of_range(const char* function, const char* argument, Eigen::Index given,
                              const char* name, Eigen::Index count) {
  throw std::invalid_argument(std::string(function) + ": " + argument + " = " +
                              std::to_string(given) + " is out of range, the model has " + name +
                              " = " + std::to_string(count));
}

void throw_data_mismatch(const char* function, const Model& model, const Data& data) {
  throw std::invalid_argument(std::string(function) + ": data does not fit the model: " +
                              difference(model, data) + "; build a new Data(model)");
}

}  // namespace uvms::detail
