// Fixed-step explicit Runge-Kutta on (r_0, quaternion, φ, ζ), design §3.
#include "uvms/simulation/integrator.hpp"

#include <cmath>

#include "../dynamics/unchecked.hpp"
#include "../model/argument_checks.hpp"
#include "uvms/math/tree_cholesky.hpp"

namespace uvms {
namespace {

// An explicit Butcher tableau: stage i is evaluated at y + h Σ_{j<i} a[i][j] k_j, time c[i] h;
// the step is y + h Σ b[i] k_i.
struct Tableau {
  int stages;
  double a[RkWorkspace::kMaxStages][RkWorkspace::kMaxStages];
  double b[RkWorkspace::kMaxStages];
  double c[RkWorkspace::kMaxStages];
};

constexpr Tableau kRk4 = {4,
                          {{}, {0.5}, {0.0, 0.5}, {0.0, 0.0, 1.0}},
                          {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0},
                          {0.0, 0.5, 0.5, 1.0}};

// Butcher (1964), the seven-stage method of order six with rational coefficients
constexpr Tableau kRk6 = {
    7,
    {{},
     {1.0 / 3.0},
     {0.0, 2.0 / 3.0},
     {1.0 / 12.0, 1.0 / 3.0, -1.0 / 12.0},
     {-1.0 / 16.0, 9.0 / 8.0, -3.0 / 16.0, -3.0 / 8.0},
     {0.0, 9.0 / 8.0, -3.0 / 8.0, -3.0 / 4.0, 1.0 / 2.0},
     {9.0 / 44.0, -9.0 / 11.0, 63.0 / 44.0, 18.0 / 11.0, 0.0, -16.0 / 11.0}},
    {11.0 / 120.0, 0.0, 27.0 / 40.0, 27.0 / 40.0, -4.0 / 15.0, -4.0 / 15.0, 11.0 / 120.0},
    {0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0 / 3.0, 1.0 / 2.0, 1.0 / 2.0, 1.0}};

// etdrk4 without damping is RK4
const Tableau& tableau(Integrator method) { return method == Integrator::rk6 ? kRk6 : kRk4; }

// q̇ = ½ [0; ω] ⊗ q with ω in Σ_I, as Eigen's coefficient order (x, y, z, w)
Eigen::Vector4d quaternion_rate(const Eigen::Quaterniond& q, const Vec3& omega) {
  const Eigen::Quaterniond w(0.0, omega.x(), omega.y(), omega.z());
  return 0.5 * (w * q).coeffs();
}

// an input held over the step
class HeldInput final : public StageInputs {
 public:
  explicit HeldInput(const Eigen::Ref<const Eigen::VectorXd>& u) : u_(u) {}
  void evaluate(double, const State&, const Eigen::VectorXd&, Eigen::VectorXd& u,
                Eigen::VectorXd&) override {
    u = u_;
  }

 private:
  const Eigen::Ref<const Eigen::VectorXd>& u_;
};

// etdrk4's functions at z = 0: e^(z/2), φ1(z/2) and e^z are 1; the weights of N_n, of N_a and
// N_b, and of N_c are RK4's
constexpr double kEtdAtZero[RkWorkspace::kEtdFunctions] = {1.0,       1.0,       1.0,
                                                           1.0 / 6.0, 1.0 / 3.0, 1.0 / 6.0};

// φ_k(z) = Σ_j z^j / (j + k)! for k = 0..3 (φ0 = e^z), z ≤ 0: by the series for |z| < 1 (where
// the closed forms lose digits to cancellation), else closed
void phi_functions(double z, double phi[4]) {
  if (std::abs(z) < 1.0) {
    double term = 1.0;  // z^j / j!
    double f[4] = {0.0, 0.0, 0.0, 0.0};
    // Σ_j z^j / (j + k)! = Σ_j term_j · j! / (j + k)!
    for (int j = 0; j < 30; ++j) {
      double scale = 1.0;
      for (int k = 0; k < 4; ++k) {
        f[k] += term * scale;
        scale /= static_cast<double>(j + k + 1);
      }
      term *= z / static_cast<double>(j + 1);
    }
    for (int k = 0; k < 4; ++k) phi[k] = f[k];
    return;
  }
  const double e = std::exp(z);
  phi[0] = e;
  phi[1] = (e - 1.0) / z;
  phi[2] = (phi[1] - 1.0) / z;
  phi[3] = (phi[2] - 0.5) / z;
}

// etdrk4's functions of the declared damping at the step's start (RkWorkspace): M from the
// start's configuration and its tree factor, M⁻¹ S column by column, the eigenpairs of
// √D (Sᵀ M⁻¹ S) √D = Q Λ Qᵀ, so that L = −M⁻¹ S D Sᵀ = −W P with W = M⁻¹ S √D Q and
// P = Qᵀ √D Sᵀ (P W = Λ), and any f(hL) = f(0) I + W diag((f(−hλ) − f(0))/λ) P. Returns false
// (then the step is RK4) if the inputs declare no damping or M is not positive definite.
bool damping_functions(const Model& model, Data& data, RkWorkspace& work, const State& state,
                       const Eigen::VectorXd& aux, StageInputs& inputs, double h) {
  const int nj = model.njoints();
  if (nj == 0 || !inputs.joint_damping(state, aux, work.damping)) return false;
  detail::poses_and_velocities(model, data, state);
  detail::body_inertias(model, data);
  data.L = detail::mass_matrix(model, data);
  if (!tree_ldlt_factor(data.tree, data.L)) return false;
  for (int j = 0; j < nj; ++j) {
    auto col = work.minv_s.col(j);
    col.setZero();
    col[6 + j] = 1.0;
    tree_ldlt_solve(data.tree, data.L, col);
  }
  work.sqrt_damping = work.damping.cwiseMax(0.0).cwiseSqrt();
  work.B.noalias() =
      work.sqrt_damping.asDiagonal() * work.minv_s.bottomRows(nj) * work.sqrt_damping.asDiagonal();
  work.eigen.compute(work.B);
  for (int k = 0; k < nj; ++k) {
    const double lambda = std::max(work.eigen.eigenvalues()[k], 0.0);
    double half[4], full[4];
    phi_functions(-0.5 * h * lambda, half);
    phi_functions(-h * lambda, full);
    // the step's functions f(z) at z = −hλ (f(0) is the RK4 value), as (f(z) − f(0)) / λ, which
    // is −h (f(z) − f(0)) / z, and −h f'(0) at λ = 0 (φ_k'(0) = 1/(k+1)!)
    const double fz[RkWorkspace::kEtdFunctions] = {
        half[0],                                  // e^(z/2)
        half[1],                                  // φ1(z/2)
        full[0],                                  // e^z
        full[1] - 3.0 * full[2] + 4.0 * full[3],  // the weight of N_n
        2.0 * full[2] - 4.0 * full[3],            // of N_a and N_b
        -full[2] + 4.0 * full[3]};                // of N_c
    // f'(0): e^(z/2) → 1/2, φ1(z/2) → 1/4, e^z → 1, and the weights' slopes
    const double slope[RkWorkspace::kEtdFunctions] = {0.5, 0.25, 1.0, 1.0 / 6.0, 1.0 / 6.0, 0.0};
    for (int f = 0; f < RkWorkspace::kEtdFunctions; ++f) {
      work.etd[f][k] = lambda * h > 1e-9 ? (fz[f] - kEtdAtZero[f]) / lambda : -h * slope[f];
    }
  }
  for (int j = 0; j < nj; ++j) work.minv_s.col(j) *= work.sqrt_damping[j];
  work.W.noalias() = work.minv_s * work.eigen.eigenvectors();
  return true;
}

// p = P v = Qᵀ √D Sᵀ v
void damped_rates(RkWorkspace& work, int nj, const Eigen::VectorXd& v) {
  work.p.noalias() =
      work.eigen.eigenvectors().transpose() * work.sqrt_damping.cwiseProduct(v.tail(nj));
}

// out += c f(hL) v for etdrk4's function f: c (f(0) v + W (g_f ∘ P v))
void add_function(RkWorkspace& work, int nj, int f, double c, const Eigen::VectorXd& v,
                  Eigen::VectorXd& out) {
  damped_rates(work, nj, v);
  work.p.array() *= work.etd[f].array();
  out += (c * kEtdAtZero[f]) * v;
  out.noalias() += c * (work.W * work.p);
}

// Cox and Matthews' ETDRK4 on ζ (the damping L exact), RK4 on the rest (etdrk4); N = ζ̇ − L ζ
void etdrk4_step(const Model& model, Data& data, RkWorkspace& work, State& state,
                 Eigen::VectorXd& aux, StageInputs& inputs, double h) {
  enum { kHalfExp, kHalfPhi1, kFullExp, kWeightN, kWeightAB, kWeightC };
  const int nj = model.njoints();
  const bool has_aux = aux.size() > 0;
  State& s = work.stage;
  constexpr double a[4] = {0.0, 0.5, 0.5, 1.0};
  for (int i = 0; i < 4; ++i) {
    // positions and aux: RK4's stages from the previous stage's rates
    s.r0 = state.r0;
    Eigen::Quaterniond q_stage = state.q0;
    s.phi = state.phi;
    if (has_aux) work.aux = aux;
    if (i > 0) {
      const double w = a[i] * h;
      s.r0 += w * work.zeta[i - 1].head<3>();
      q_stage.coeffs() += w * work.q_dot[i - 1];
      s.phi += w * work.zeta[i - 1].tail(nj);
      if (has_aux) work.aux += w * work.aux_dot[i - 1];
    }
    // ζ: a = E ζ_n + h/2 φ1 N_n, b = E ζ_n + h/2 φ1 N_a, c = E a + h/2 φ1 (2 N_b − N_n), with
    // E = e^(hL/2), φ1 = φ1(hL/2)
    s.zeta.setZero();
    switch (i) {
      case 0:
        s.zeta = state.zeta;
        break;
      case 1:
        add_function(work, nj, kHalfExp, 1.0, state.zeta, s.zeta);
        add_function(work, nj, kHalfPhi1, 0.5 * h, work.zeta_dot[0], s.zeta);
        break;
      case 2:
        add_function(work, nj, kHalfExp, 1.0, state.zeta, s.zeta);
        add_function(work, nj, kHalfPhi1, 0.5 * h, work.zeta_dot[1], s.zeta);
        break;
      default: {
        Eigen::VectorXd& forcing = work.zeta[4];
        forcing = 2.0 * work.zeta_dot[2] - work.zeta_dot[0];
        add_function(work, nj, kHalfExp, 1.0, work.zeta[1], s.zeta);
        add_function(work, nj, kHalfPhi1, 0.5 * h, forcing, s.zeta);
        break;
      }
    }
    s.q0 = q_stage.normalized();
    work.zeta[i] = s.zeta;
    work.q_dot[i] = quaternion_rate(q_stage, s.zeta.segment<3>(3));
    inputs.evaluate(a[i] * h, s, work.aux, work.u[i], work.aux_dot[i]);
    // N_i = ζ̇ − L ζ = ζ̇ + W P ζ
    work.zeta_dot[i] = detail::forward_dynamics(model, data, s, work.u[i]);
    damped_rates(work, nj, s.zeta);
    work.zeta_dot[i].noalias() += work.W * work.p;
  }
  // positions and aux: RK4's weights; ζ: e^(hL) ζ_n + h (α N_n + β (N_a + N_b) + γ N_c)
  constexpr double b[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
  Eigen::Vector4d q = state.q0.coeffs();
  for (int i = 0; i < 4; ++i) {
    const double w = b[i] * h;
    state.r0 += w * work.zeta[i].head<3>();
    q += w * work.q_dot[i];
    state.phi += w * work.zeta[i].tail(nj);
    if (has_aux) aux += w * work.aux_dot[i];
  }
  state.q0.coeffs() = q.normalized();
  Eigen::VectorXd& next = work.zeta[5];
  Eigen::VectorXd& ab = work.zeta[6];
  next.setZero();
  add_function(work, nj, kFullExp, 1.0, state.zeta, next);
  add_function(work, nj, kWeightN, h, work.zeta_dot[0], next);
  ab = work.zeta_dot[1] + work.zeta_dot[2];
  add_function(work, nj, kWeightAB, h, ab, next);
  add_function(work, nj, kWeightC, h, work.zeta_dot[3], next);
  state.zeta = next;
}

}  // namespace

std::string_view integrator_name(Integrator method) {
  return kIntegratorNames[static_cast<std::size_t>(method)];
}

RkWorkspace::RkWorkspace(const Model& model, int naux)
    : stage(model),
      aux(Eigen::VectorXd::Zero(naux)),
      damping(Eigen::VectorXd::Zero(model.njoints())),
      sqrt_damping(Eigen::VectorXd::Zero(model.njoints())),
      p(Eigen::VectorXd::Zero(model.njoints())),
      W(Eigen::MatrixXd::Zero(model.nv(), model.njoints())),
      B(Eigen::MatrixXd::Zero(model.njoints(), model.njoints())),
      minv_s(Eigen::MatrixXd::Zero(model.nv(), model.njoints())),
      eigen(model.njoints()) {
  for (int i = 0; i < kMaxStages; ++i) {
    zeta[i] = Eigen::VectorXd::Zero(model.nv());
    zeta_dot[i] = Eigen::VectorXd::Zero(model.nv());
    u[i] = Eigen::VectorXd::Zero(model.nv());
    aux_dot[i] = Eigen::VectorXd::Zero(naux);
    q_dot[i].setZero();
  }
  for (Eigen::VectorXd& g : etd) g = Eigen::VectorXd::Zero(model.njoints());
}

void rk_step(Integrator method, const Model& model, Data& data, RkWorkspace& work, State& state,
             const Eigen::Ref<const Eigen::VectorXd>& u, double h) {
  detail::check_size("rk_step", "u", u.size(), "nv", model.nv());
  HeldInput held(u);
  Eigen::VectorXd none;  // no auxiliary states (an empty vector allocates nothing)
  rk_step(method, model, data, work, state, none, held, h);
}

void rk_step(Integrator method, const Model& model, Data& data, RkWorkspace& work, State& state,
             Eigen::VectorXd& aux, StageInputs& inputs, double h) {
  detail::check_data_and_state("rk_step", model, data, state);
  detail::check_size("rk_step", "work.u[0]", work.u[0].size(), "nv", model.nv());
  detail::check_size("rk_step", "aux", aux.size(), "naux", work.aux.size(), "the workspace");
  if (method == Integrator::etdrk4 && damping_functions(model, data, work, state, aux, inputs, h)) {
    etdrk4_step(model, data, work, state, aux, inputs, h);
    return;
  }
  const Tableau& t = tableau(method);
  const int nj = model.njoints();
  const bool has_aux = aux.size() > 0;
  State& s = work.stage;
  for (int i = 0; i < t.stages; ++i) {
    // stage state: y + h Σ a_ij k_j
    // the quaternion's stage value stays unnormalized in its own (linear) rate, which keeps the
    // method's order; the dynamics see it normalized
    s.r0 = state.r0;
    Eigen::Quaterniond q_stage = state.q0;
    s.phi = state.phi;
    s.zeta = state.zeta;
    if (has_aux) work.aux = aux;
    for (int j = 0; j < i; ++j) {
      if (t.a[i][j] == 0.0) continue;
      const double w = t.a[i][j] * h;
      s.r0 += w * work.zeta[j].head<3>();
      q_stage.coeffs() += w * work.q_dot[j];
      s.phi += w * work.zeta[j].tail(nj);
      s.zeta += w * work.zeta_dot[j];
      if (has_aux) work.aux += w * work.aux_dot[j];
    }
    s.q0 = q_stage.normalized();
    work.zeta[i] = s.zeta;
    work.q_dot[i] = quaternion_rate(q_stage, s.zeta.segment<3>(3));
    inputs.evaluate(t.c[i] * h, s, work.aux, work.u[i], work.aux_dot[i]);
    work.zeta_dot[i] = detail::forward_dynamics(model, data, s, work.u[i]);
  }
  // y + h Σ b_i k_i
  Eigen::Vector4d q = state.q0.coeffs();
  for (int i = 0; i < t.stages; ++i) {
    if (t.b[i] == 0.0) continue;
    const double w = t.b[i] * h;
    state.r0 += w * work.zeta[i].head<3>();
    q += w * work.q_dot[i];
    state.phi += w * work.zeta[i].tail(nj);
    state.zeta += w * work.zeta_dot[i];
    if (has_aux) aux += w * work.aux_dot[i];
  }
  state.q0.coeffs() = q.normalized();
}

}  // namespace uvms
