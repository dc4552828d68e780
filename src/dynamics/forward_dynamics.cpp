// Forward dynamics of eq. 13 through the mass matrix and its tree LᵀDL factorization.
#include "uvms/dynamics/forward_dynamics.hpp"

#include <limits>

#include "../model/argument_checks.hpp"
#include "unchecked.hpp"
#include "uvms/math/tree_cholesky.hpp"

namespace uvms {

const Eigen::VectorXd& forward_dynamics_crba(const Model& model, Data& data, const State& state,
                                             const Eigen::Ref<const Eigen::VectorXd>& u) {
  detail::check_data_and_state("forward_dynamics_crba", model, data, state);
  detail::check_size("forward_dynamics_crba", "u", u.size(), "nv", model.nv());
  detail::body_stages(model, data, state);
  // bias N ζ + f_D: inverse dynamics at zero acceleration
  detail::bias_pass(model, data);
  // M ζ̇ = u − bias
  detail::mass_matrix(model, data);
  data.L = data.M;
  data.zeta_dot = u - data.bias;
  if (tree_ldlt_factor(data.tree, data.L)) {
    tree_ldlt_solve(data.tree, data.L, data.zeta_dot);
  } else {
    ++data.indefinite_pivots;
    data.zeta_dot.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return data.zeta_dot;
}

}  // namespace uvms
