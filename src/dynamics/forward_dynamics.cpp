// Forward dynamics of eq. 13 through the mass matrix and its tree LᵀDL factorization.
#include "uvms/dynamics/forward_dynamics.hpp"

#include <limits>

#include "../kinematics/poses_and_velocities.hpp"
#include "uvms/dynamics/inverse_dynamics.hpp"
#include "uvms/dynamics/mass_matrix.hpp"
#include "uvms/hydrodynamics/external_forces.hpp"
#include "uvms/kinematics/kinematics.hpp"
#include "uvms/math/tree_cholesky.hpp"
#include "uvms/momentum/momentum.hpp"

namespace uvms {

const Eigen::VectorXd& forward_dynamics_crba(const Model& model, Data& data, const State& state,
                                             const Eigen::Ref<const Eigen::VectorXd>& u) {
  detail::poses_and_velocities(model, data, state);
  body_inertias(model, data);
  external_forces(model, data);
  // bias N ζ + f_D: inverse dynamics at zero acceleration
  bias_pass(model, data);
  // M ζ̇ = u − bias
  mass_matrix(model, data);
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
