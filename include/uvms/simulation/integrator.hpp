#pragma once
/// \file
/// Fixed-step explicit Runge-Kutta methods on (r_0, quaternion, φ, ζ) (design §3): classic RK4
/// (the paper's and design's method, and the one compared with MuJoCo's RK4) and Butcher's
/// seven-stage sixth-order method, RK6 (J. C. Butcher, "On Runge-Kutta processes of high order",
/// J. Austral. Math. Soc. 4, 1964; the tableau is in integrator.cpp). The quaternion is integrated
/// with ω in Σ_I, q̇ = ½ [0; ω] ⊗ q, and renormalised after each step.
///
/// The input u can be held over the step, or evaluated at every stage by a StageInputs: the
/// actuators whose output depends on the state within the step (a servo loop on the joint
/// rates, thrust fixed in the vehicle frame), with auxiliary states of their own (a servo's
/// integral) integrated by the same method alongside the mechanics. Holding such an input over
/// the step would cut the method to first order in h.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string_view>

#include "uvms/math/symmetric_eigen.hpp"
#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"

namespace uvms {

/// The fixed-step method.
enum class Integrator {
  rk4,  ///< classic Runge-Kutta, 4 stages, order 4
  rk6,  ///< Butcher's (1964), 7 stages, order 6
  /// Exponential time differencing RK4 (S. M. Cox and P. C. Matthews, "Exponential time
  /// differencing for stiff systems", J. Comput. Phys. 176, 2002): the linear part of the joint
  /// inputs that the inputs declare (StageInputs::joint_damping: the servo loops' K_p and their
  /// integrals), with the mass matrix of the step's start, is integrated exactly through its
  /// matrix functions, and with it the positions' motion; the rest of the dynamics by the
  /// exponential RK4 stages. Order 4, and no step limit from the servos' stiff mode. Without
  /// declared damping it is RK4.
  etdrk4,
  /// Hochbruck and Ostermann's exponential Runge-Kutta method of stiff order 4 (SIAM J. Numer.
  /// Anal. 43, 2005; 5 stages) with the same linear part as etdrk4, whose stages lose order
  /// when the rest of the dynamics depends on the fast modes. Without declared damping it is RK4.
  exprk4,
};

/// The names in scenario files and summary.json, in the enum's order.
inline constexpr std::array<const char*, 4> kIntegratorNames = {"rk4", "rk6", "etdrk4", "exprk4"};

/// "rk4", "rk6", "etdrk4" or "exprk4".
std::string_view integrator_name(Integrator method);

/// The joints' velocity damping in an input (a servo's proportional loop, and its integral):
///   u_(6+j) = −d_j (φ̇_j − c aux_j) + (terms whose dependence on the state is mild),
///   and, with `integrals`, aux_dot_j = −φ̇_j + (mild terms) for every joint with d_j > 0
/// (the auxiliary states are then the joints' rate-error integrals, naux = njoints). Integrator::
/// etdrk4 takes this linear part exactly.
struct JointDamping {
  explicit JointDamping(int njoints = 0) : d(Eigen::VectorXd::Zero(njoints)) {}
  Eigen::VectorXd d;            ///< N m s/rad per joint, each ≥ 0
  bool integrals = false;       ///< whether aux holds the joints' rate-error integrals
  double integral_ratio = 0.0;  ///< c ≥ 0, 1/s: the integrals' torque gain is c d_j
};

/// Inputs evaluated at every stage.
class StageInputs {
 public:
  virtual ~StageInputs() = default;
  /// Fills u (nv) and aux_dot, the rates of the auxiliary states, for the stage at `dt` seconds
  /// into the step (c_i h: 0, h/2, h/2, h for RK4), at the stage state `stage` (its quaternion
  /// normalised) and auxiliary states `aux`. Must allocate nothing.
  virtual void evaluate(double dt, const State& stage, const Eigen::VectorXd& aux,
                        Eigen::VectorXd& u, Eigen::VectorXd& aux_dot) = 0;
  /// The stiff part of the joint inputs at the step's start `state`, `aux` (JointDamping).
  /// Returns false for none (the default: etdrk4 is then RK4). Must allocate nothing.
  virtual bool joint_damping(const State& state, const Eigen::VectorXd& aux, JointDamping& out) {
    (void)state, (void)aux, (void)out;
    return false;
  }
};

/// What the exponential methods' linear part in an RkWorkspace was built for (exponential_rk.cpp).
struct LinearPartKey {
  explicit LinearPartKey(int njoints = 0) : damping(njoints), phi(Eigen::VectorXd::Zero(njoints)) {}
  bool valid = false;  ///< false: the next exponential step builds it
  Integrator method = Integrator::etdrk4;
  double h = 0.0;
  JointDamping damping;                                    ///< as the inputs declared it
  Eigen::VectorXd phi;                                     ///< the joint angles, rad
  Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();  ///< the vehicle's attitude
  long builds = 0;                                         ///< how many times it was built
};

/// Workspace for rk_step (sized once, for every method; the step allocates nothing).
struct RkWorkspace {
  static constexpr int kMaxStages = 7;
  /// `naux`: the number of auxiliary states of the StageInputs it will be used with.
  explicit RkWorkspace(const Model& model, int naux = 0);
  State stage;                           ///< the state at which a stage is evaluated
  Eigen::VectorXd zeta[kMaxStages];      ///< ζ at the stages (gives ṙ_0 and φ̇)
  Eigen::Vector4d q_dot[kMaxStages];     ///< quaternion rates (x, y, z, w) at the stages
  Eigen::VectorXd zeta_dot[kMaxStages];  ///< ζ̇ at the stages
  Eigen::VectorXd u[kMaxStages];         ///< the input at the stages
  Eigen::VectorXd aux;                   ///< the auxiliary states at a stage
  /// The base's acceleration [r̈_0; ω̇_0] (Σ_I) as the last step's own forward dynamics gave it:
  /// at its first stage (c = 0: the step's start state and input, exact) and at its last stage
  /// with c = 1 (at t + h, at that stage's state, which differs from the step's result by
  /// O(h³) for RK4). What the navigation sensors' IMU reads, at no extra cost.
  Eigen::Matrix<double, 6, 1> base_acceleration_start = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> base_acceleration_end = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::VectorXd aux_dot[kMaxStages];  ///< their rates at the stages
  /// etdrk4 and exprk4 (exponential_rk.cpp): the damping declared; with √D (Sᵀ M⁻¹ S) √D = Q Λ Qᵀ
  /// (S selects the joint rates from ζ, D = diag(d)), W = M⁻¹ S √D Q; for each mode k the 2 × 2
  /// matrices φ_m(Z_k/2) and φ_m(Z_k), m = 1..5, in phi_half[m − 1].col(k), phi_full[m − 1]
  /// (Eigen's column order); and the stages' scratch
  static constexpr int kPhiMatrices = 5;
  /// The linear part (M and what follows from it) is kept from one step to the next while h and
  /// the declared damping are unchanged and neither a joint angle nor the vehicle's attitude has
  /// moved by more than this from where it was built, rad (0: built at every step). What it
  /// leaves out goes into the remainder N, which the method integrates to its order all the same;
  /// docs/simulation.md gives the accuracy it was chosen by.
  double linear_part_angle = kDefaultLinearPartAngle;
  static constexpr double kDefaultLinearPartAngle = 0.02;
  /// After changing the model's inertia between steps, set linear_part.valid = false.
  LinearPartKey linear_part;
  JointDamping damping;
  Eigen::VectorXd sqrt_damping, p, s, alpha, beta;
  Eigen::Matrix<double, 4, Eigen::Dynamic> phi_half[kPhiMatrices], phi_full[kPhiMatrices];
  Eigen::MatrixXd W, B, minv_s;
  Eigen::VectorXd etd_y, etd_forcing, etd_forcing_z, etd_next_z, etd_scaled, etd_alpha_y,
      etd_beta_y;
  /// the modal coordinates (p, s) of w_n ([0]) and of each stage's remainder ([i + 1])
  Eigen::VectorXd etd_p[kMaxStages + 1], etd_s[kMaxStages + 1];
  /// the method's coefficients as each mode's 2 × 2 matrix functions and their values at 0, built
  /// with the linear part: row i (the last: the weights), slot 0 its exponential and slot j + 1
  /// its coefficient of stage j, plain [0] and integrated [1]
  static constexpr int kMaxExpStages = 5;
  struct ExpTerms {
    Eigen::Matrix<double, 4, Eigen::Dynamic> F[kMaxExpStages + 1][2];
    double f0[kMaxExpStages + 1][2] = {};
  };
  ExpTerms etd_terms[kMaxExpStages + 1];
  SymmetricEigen eigen;
};

/// One step of length h of `method` with u held constant over the step. Throws
/// std::invalid_argument, in every build type, if data does not fit the model (Model::check),
/// state.phi has not njoints entries, state.zeta, u or the workspace's vectors not nv; the
/// message names the argument, the size given and the size needed.
void rk_step(Integrator method, const Model& model, Data& data, RkWorkspace& work, State& state,
             const Eigen::Ref<const Eigen::VectorXd>& u, double h);

/// One step of length h of `method` with the input evaluated at every stage; `aux` (the
/// auxiliary states, as many as the workspace was sized for) advances with the state.
/// Afterwards work.u[0] holds the input at the start of the step. Throws as the other, and if
/// aux has not as many entries as the workspace was sized for.
void rk_step(Integrator method, const Model& model, Data& data, RkWorkspace& work, State& state,
             Eigen::VectorXd& aux, StageInputs& inputs, double h);

/// One RK4 step with u held constant over the step.
inline void rk4_step(const Model& model, Data& data, RkWorkspace& work, State& state,
                     const Eigen::Ref<const Eigen::VectorXd>& u, double h) {
  rk_step(Integrator::rk4, model, data, work, state, u, h);
}

/// One RK4 step with the input evaluated at every stage.
inline void rk4_step(const Model& model, Data& data, RkWorkspace& work, State& state,
                     Eigen::VectorXd& aux, StageInputs& inputs, double h) {
  rk_step(Integrator::rk4, model, data, work, state, aux, inputs, h);
}

}  // namespace uvms
