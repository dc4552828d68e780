// The plant state, sized for a model.
#include "uvms/model/state.hpp"

namespace uvms {

State::State(const Model& model)
    : phi(Eigen::VectorXd::Zero(model.njoints())), zeta(Eigen::VectorXd::Zero(model.nv())) {}

}  // namespace uvms
