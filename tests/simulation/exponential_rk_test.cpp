// The exponential methods keep their linear part (M and its modes) from step to step while the
// configuration, h and the declared damping hold: they build it again when one of them changes,
// and keeping it costs no accuracy a test at the servos' stiff step can see.
#include <gtest/gtest.h>

#include <cmath>

#include "test_models.hpp"
#include "uvms/dynamics/forward_dynamics.hpp"
#include "uvms/simulation/integrator.hpp"

namespace uvms {
namespace {

// PI velocity servos on every joint, as the plant's (K_p = 2π 10 Hz J_j with J_j the mass
// matrix's diagonal at the start, K_i = 2π 2 Hz K_p), with the joint rates commanded; the
// vehicle free (no base wrench)
class Servos final : public StageInputs {
 public:
  Servos(const Model& model, const Eigen::VectorXd& command) : command_(command) {
    Data data(model);
    forward_dynamics_crba(model, data, test::reference_state(model),
                          Eigen::VectorXd::Zero(model.nv()));
    kp_ = 2.0 * M_PI * 10.0 * data.M.diagonal().tail(model.njoints());
  }
  void evaluate(double, const State& stage, const Eigen::VectorXd& aux, Eigen::VectorXd& u,
                Eigen::VectorXd& aux_dot) override {
    const int nj = static_cast<int>(kp_.size());
    u.head<6>().setZero();
    aux_dot = command_ - stage.zeta.tail(nj);
    u.tail(nj) = kp_.cwiseProduct(aux_dot) + kRatio * kp_.cwiseProduct(aux);
  }
  bool joint_damping(const State&, const Eigen::VectorXd&, JointDamping& out) override {
    out.d = kp_;
    out.integrals = true;
    out.integral_ratio = kRatio;
    return true;
  }
  Eigen::VectorXd command_;
  Eigen::VectorXd kp_;
  static constexpr double kRatio = 2.0 * M_PI * 2.0;
};

struct Outcome {
  State state;
  long builds = 0;
};

// 0.5 s at h, the joints commanded to 0.2 rad/s from rest
Outcome run(const Model& model, Integrator method, double h, double angle) {
  Data data(model);
  RkWorkspace work(model, model.njoints());
  work.linear_part_angle = angle;
  State state = test::reference_state(model);
  Eigen::VectorXd aux = Eigen::VectorXd::Zero(model.njoints());
  Servos servos(model, Eigen::VectorXd::Constant(model.njoints(), 0.2));
  const int steps = static_cast<int>(std::lround(0.5 / h));
  for (int k = 0; k < steps; ++k) rk_step(method, model, data, work, state, aux, servos, h);
  return {state, work.linear_part.builds};
}

double distance(const State& a, const State& b) {
  return (a.phi - b.phi).norm() + (a.zeta - b.zeta).norm() + (a.r0 - b.r0).norm() +
         a.q0.angularDistance(b.q0);
}

TEST(ExponentialRk, BuildsTheLinearPartAgainAsTheJointsMove) {
  const Model model = test::load_test_model("paper_uvms");
  const double h = 0.01;  // 50 steps; the joints move by about 0.1 rad
  EXPECT_EQ(run(model, Integrator::etdrk4, h, 0.0).builds, 50);
  const long kept = run(model, Integrator::etdrk4, h, 0.02).builds;
  // about once per 0.02 rad of the fastest joint, not once per step
  EXPECT_GE(kept, 4);
  EXPECT_LE(kept, 12);
  // a looser limit, fewer builds
  EXPECT_LT(run(model, Integrator::etdrk4, h, 0.05).builds, kept);
}

TEST(ExponentialRk, BuildsTheLinearPartAgainWhenTheDampingOrTheStepChanges) {
  const Model model = test::load_test_model("paper_uvms");
  Data data(model);
  RkWorkspace work(model, model.njoints());
  State state = test::reference_state(model);
  Eigen::VectorXd aux = Eigen::VectorXd::Zero(model.njoints());
  Servos servos(model, Eigen::VectorXd::Zero(model.njoints()));  // nearly at rest
  auto step = [&](double h, Integrator method = Integrator::etdrk4) {
    rk_step(method, model, data, work, state, aux, servos, h);
  };
  step(0.01);
  step(0.01);
  EXPECT_EQ(work.linear_part.builds, 1);
  step(0.005);  // another h
  EXPECT_EQ(work.linear_part.builds, 2);
  servos.kp_[2] *= 2.0;  // another damping
  step(0.005);
  EXPECT_EQ(work.linear_part.builds, 3);
  work.linear_part.valid = false;  // what a caller does after changing the model's inertia
  step(0.005);
  EXPECT_EQ(work.linear_part.builds, 4);
  step(0.005);
  EXPECT_EQ(work.linear_part.builds, 4);
  step(0.005, Integrator::exprk4);  // another method: its coefficients' mode matrices
  EXPECT_EQ(work.linear_part.builds, 5);
}

// at h = 0.025 s (|λ| h ≈ 3 for the stiffest mode, beyond RK4's stability interval), the
// kept linear part's error against a fine RK4 run is within 1.5 times the one built at every
// step, and both are small against the motion
TEST(ExponentialRk, KeepingTheLinearPartKeepsTheAccuracy) {
  const Model model = test::load_test_model("paper_uvms");
  const State reference = run(model, Integrator::rk4, 0.5 / 4096, 0.0).state;
  for (const Integrator method : {Integrator::etdrk4, Integrator::exprk4}) {
    SCOPED_TRACE(std::string(integrator_name(method)));
    const Outcome every = run(model, method, 0.025, 0.0);
    const Outcome kept = run(model, method, 0.025, RkWorkspace::kDefaultLinearPartAngle);
    EXPECT_LT(kept.builds, every.builds);
    const double e_every = distance(every.state, reference);
    const double e_kept = distance(kept.state, reference);
    EXPECT_LT(e_every, 1e-4);
    EXPECT_LT(e_kept, 1.5 * e_every);
  }
}

}  // namespace
}  // namespace uvms
