#pragma once
/// \file
/// Fixed-step RK4 on (r_0, quaternion, φ, ζ) (design §3). The quaternion is integrated with
/// ω in Σ_I, q̇ = ½ [0; ω] ⊗ q, and renormalised after each step.
///
/// The input u can be held over the step, or evaluated at every stage by a StageInputs: the
/// actuators whose output depends on the state within the step (a servo loop on the joint
/// rates, thrust fixed in the vehicle frame), with auxiliary states of their own (a servo's
/// integral) integrated by the same RK4 alongside the mechanics. Holding such an input over the
/// step would cut the method to first order in h.

#include <Eigen/Core>

#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"

namespace uvms {

/// Inputs evaluated at every RK4 stage.
class StageInputs {
 public:
  virtual ~StageInputs() = default;
  /// Fills u (nv) and aux_dot, the rates of the auxiliary states, for the stage at `dt` seconds
  /// into the step (0, h/2, h/2, h), at the stage state `stage` (its quaternion normalised) and
  /// auxiliary states `aux`. Must allocate nothing.
  virtual void evaluate(double dt, const State& stage, const Eigen::VectorXd& aux,
                        Eigen::VectorXd& u, Eigen::VectorXd& aux_dot) = 0;
};

/// Workspace for rk4_step (sized once; the step allocates nothing).
struct Rk4Workspace {
  /// `naux`: the number of auxiliary states of the StageInputs it will be used with.
  explicit Rk4Workspace(const Model& model, int naux = 0);
  State stage;                  ///< the state at which a stage is evaluated
  Eigen::VectorXd zeta[4];      ///< ζ at the four stages (gives ṙ_0 and φ̇)
  Eigen::Vector4d q_dot[4];     ///< quaternion rates (x, y, z, w) at the four stages
  Eigen::VectorXd zeta_dot[4];  ///< ζ̇ at the four stages
  Eigen::VectorXd u[4];         ///< the input at the four stages
  Eigen::VectorXd aux;          ///< the auxiliary states at a stage
  Eigen::VectorXd aux_dot[4];   ///< their rates at the four stages
};

/// One RK4 step of length h with u held constant over the step.
void rk4_step(const Model& model, Data& data, Rk4Workspace& work, State& state,
              const Eigen::Ref<const Eigen::VectorXd>& u, double h);

/// One RK4 step of length h with the input evaluated at every stage; `aux` (the auxiliary
/// states, as many as the workspace was sized for) advances with the state. Afterwards
/// work.u[0] holds the input at the start of the step.
void rk4_step(const Model& model, Data& data, Rk4Workspace& work, State& state,
              Eigen::VectorXd& aux, StageInputs& inputs, double h);

}  // namespace uvms
