// Fixed-step explicit Runge-Kutta on (r_0, quaternion, φ, ζ), design §3.
#include "uvms/simulation/integrator.hpp"

#include "../dynamics/unchecked.hpp"
#include "../model/argument_checks.hpp"
#include "exponential_rk.hpp"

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

}  // namespace

std::string_view integrator_name(Integrator method) {
  return kIntegratorNames[static_cast<std::size_t>(method)];
}

RkWorkspace::RkWorkspace(const Model& model, int naux)
    : stage(model),
      aux(Eigen::VectorXd::Zero(naux)),
      linear_part(model.njoints()),
      damping(model.njoints()),
      sqrt_damping(Eigen::VectorXd::Zero(model.njoints())),
      p(Eigen::VectorXd::Zero(model.njoints())),
      s(Eigen::VectorXd::Zero(model.njoints())),
      alpha(Eigen::VectorXd::Zero(model.njoints())),
      beta(Eigen::VectorXd::Zero(model.njoints())),
      W(Eigen::MatrixXd::Zero(model.nv(), model.njoints())),
      B(Eigen::MatrixXd::Zero(model.njoints(), model.njoints())),
      minv_s(Eigen::MatrixXd::Zero(model.nv(), model.njoints())),
      etd_y(Eigen::VectorXd::Zero(model.nv())),
      etd_forcing(Eigen::VectorXd::Zero(model.nv())),
      etd_forcing_z(Eigen::VectorXd::Zero(naux)),
      etd_next_z(Eigen::VectorXd::Zero(naux)),
      etd_scaled(Eigen::VectorXd::Zero(model.njoints())),
      etd_alpha_y(Eigen::VectorXd::Zero(model.njoints())),
      etd_beta_y(Eigen::VectorXd::Zero(model.njoints())),
      eigen(model.njoints()) {
  for (int i = 0; i < kMaxStages; ++i) {
    zeta[i] = Eigen::VectorXd::Zero(model.nv());
    zeta_dot[i] = Eigen::VectorXd::Zero(model.nv());
    u[i] = Eigen::VectorXd::Zero(model.nv());
    aux_dot[i] = Eigen::VectorXd::Zero(naux);
    q_dot[i].setZero();
  }
  for (int i = 0; i <= kMaxStages; ++i) {
    etd_p[i] = Eigen::VectorXd::Zero(model.njoints());
    etd_s[i] = Eigen::VectorXd::Zero(model.njoints());
  }
  for (ExpTerms& row : etd_terms) {
    for (auto& slot : row.F) {
      for (auto& F : slot) F = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, model.njoints());
    }
  }
  for (int m = 0; m < kPhiMatrices; ++m) {
    phi_half[m] = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, model.njoints());
    phi_full[m] = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, model.njoints());
  }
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
  const bool exponential = method == Integrator::etdrk4 || method == Integrator::exprk4;
  if (exponential && detail::exponential_rk_step(method, model, data, work, state, aux, inputs, h))
    return;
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
    work.q_dot[i] = detail::quaternion_rate(q_stage, s.zeta.segment<3>(3));
    inputs.evaluate(t.c[i] * h, s, work.aux, work.u[i], work.aux_dot[i]);
    work.zeta_dot[i] = detail::forward_dynamics(model, data, s, work.u[i]);
    if (t.c[i] == 0.0) work.base_acceleration_start = work.zeta_dot[i].head<6>();
    if (t.c[i] == 1.0) work.base_acceleration_end = work.zeta_dot[i].head<6>();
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
