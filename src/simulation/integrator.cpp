// Fixed-step RK4 on (r_0, quaternion, φ, ζ), design §3.
#include "uvms/simulation/integrator.hpp"

#include <cassert>

#include "uvms/dynamics/forward_dynamics.hpp"

namespace uvms {
namespace {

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

}  // namespace

Rk4Workspace::Rk4Workspace(const Model& model, int naux)
    : stage(model), aux(Eigen::VectorXd::Zero(naux)) {
  for (int i = 0; i < 4; ++i) {
    zeta[i] = Eigen::VectorXd::Zero(model.nv());
    zeta_dot[i] = Eigen::VectorXd::Zero(model.nv());
    u[i] = Eigen::VectorXd::Zero(model.nv());
    aux_dot[i] = Eigen::VectorXd::Zero(naux);
    q_dot[i].setZero();
  }
}

void rk4_step(const Model& model, Data& data, Rk4Workspace& work, State& state,
              const Eigen::Ref<const Eigen::VectorXd>& u, double h) {
  HeldInput held(u);
  Eigen::VectorXd none;  // no auxiliary states (an empty vector allocates nothing)
  rk4_step(model, data, work, state, none, held, h);
}

void rk4_step(const Model& model, Data& data, Rk4Workspace& work, State& state,
              Eigen::VectorXd& aux, StageInputs& inputs, double h) {
  assert(aux.size() == work.aux.size());
  const int nj = model.njoints();
  State& s = work.stage;
  constexpr double kStageFraction[4] = {0.0, 0.5, 0.5, 1.0};
  for (int i = 0; i < 4; ++i) {
    // stage state: y + c h k_{i−1}
    // the quaternion's stage value stays unnormalized in its own (linear) rate, which keeps the
    // fourth order; the dynamics see it normalized
    const double ch = kStageFraction[i] * h;
    Eigen::Quaterniond q_stage;
    if (i == 0) {
      s.r0 = state.r0;
      q_stage = state.q0;
      s.phi = state.phi;
      s.zeta = state.zeta;
      work.aux = aux;
    } else {
      s.r0 = state.r0 + ch * work.zeta[i - 1].head<3>();
      q_stage.coeffs() = state.q0.coeffs() + ch * work.q_dot[i - 1];
      s.phi = state.phi + ch * work.zeta[i - 1].tail(nj);
      s.zeta = state.zeta + ch * work.zeta_dot[i - 1];
      work.aux = aux + ch * work.aux_dot[i - 1];
    }
    s.q0 = q_stage.normalized();
    work.zeta[i] = s.zeta;
    work.q_dot[i] = quaternion_rate(q_stage, s.zeta.segment<3>(3));
    inputs.evaluate(ch, s, work.aux, work.u[i], work.aux_dot[i]);
    work.zeta_dot[i] = forward_dynamics(model, data, s, work.u[i]);
  }
  // y + h/6 (k1 + 2 k2 + 2 k3 + k4)
  const double h6 = h / 6.0;
  state.r0 += h6 * (work.zeta[0].head<3>() + 2.0 * work.zeta[1].head<3>() +
                    2.0 * work.zeta[2].head<3>() + work.zeta[3].head<3>());
  state.q0.coeffs() = (state.q0.coeffs() + h6 * (work.q_dot[0] + 2.0 * work.q_dot[1] +
                                                 2.0 * work.q_dot[2] + work.q_dot[3]))
                          .normalized();
  state.phi += h6 * (work.zeta[0].tail(nj) + 2.0 * work.zeta[1].tail(nj) +
                     2.0 * work.zeta[2].tail(nj) + work.zeta[3].tail(nj));
  state.zeta +=
      h6 * (work.zeta_dot[0] + 2.0 * work.zeta_dot[1] + 2.0 * work.zeta_dot[2] + work.zeta_dot[3]);
  if (aux.size() > 0) {
    aux += h6 * (work.aux_dot[0] + 2.0 * work.aux_dot[1] + 2.0 * work.aux_dot[2] + work.aux_dot[3]);
  }
}

}  // namespace uvms
