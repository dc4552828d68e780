#pragma once
/// \file
/// Fixed-step RK4 on (r_0, quaternion, φ, ζ) (design §3). The quaternion is integrated with
/// ω in Σ_I, q̇ = ½ [0; ω] ⊗ q, and renormalised after each step.

#include <Eigen/Core>

#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"

namespace uvms {

/// Workspace for rk4_step (sized once; the step allocates nothing).
struct Rk4Workspace {
  explicit Rk4Workspace(const Model& model);
  State stage;                  ///< the state at which a stage is evaluated
  Eigen::VectorXd zeta[4];      ///< ζ at the four stages (gives ṙ_0 and φ̇)
  Eigen::Vector4d q_dot[4];     ///< quaternion rates (x, y, z, w) at the four stages
  Eigen::VectorXd zeta_dot[4];  ///< ζ̇ at the four stages
};

/// One RK4 step of length h with u held constant over the step.
void rk4_step(const Model& model, Data& data, Rk4Workspace& work, State& state,
              const Eigen::Ref<const Eigen::VectorXd>& u, double h);

}  // namespace uvms
