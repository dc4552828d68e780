// The plant: a trimmed robot at rest stays at rest, thrust moves the vehicle the way it points,
// the step applies what the actuators hold, keeps RK4's fourth order (and RK6's sixth) with the
// actuators in the loop, and does a step in which a servo clamp switches in substeps (design §5-6).
#include "uvms/simulation/plant.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_models.hpp"
#include "uvms/dynamics/forward_dynamics.hpp"

namespace uvms {
namespace {

// the default robot at the case 1 start (its reference configuration), at rest
State case1_start(const Model& model) { return test::reference_state(model); }

SensorSettings ideal_sensors() {
  SensorSettings s;
  s.position_noise = 0.0;
  s.attitude_noise = 0.0;
  return s;
}

TEST(Plant, TrimmedRobotAtRestStaysAtRest) {
  const Model model = test::load_test_model("paper_uvms");
  const State start = case1_start(model);
  Plant plant(model, ActuatorSettings{}, SensorSettings{}, start, Vec3::Zero(), 1);
  plant.thrusters().set_voltages(Eigen::VectorXd::Zero(6));
  plant.servos().set_velocity_commands(Eigen::VectorXd::Zero(model.njoints()));
  for (int k = 0; k < 1000; ++k) plant.step(1e-3);
  EXPECT_NEAR(plant.time(), 1.0, 1e-12);
  EXPECT_LT((plant.state().r0 - start.r0).norm(), 1e-6);
  EXPECT_LT(plant.state().q0.angularDistance(start.q0), 1e-6);
  EXPECT_LT((plant.state().phi - start.phi).norm(), 1e-6);
  EXPECT_LT(plant.state().zeta.norm(), 1e-6);
  // the servos hold the arms against their weight in water without saturating
  EXPECT_GT(plant.applied_input().tail(model.njoints()).norm(), 0.1);
  EXPECT_FALSE(plant.servos().any_saturated());
}

TEST(Plant, EachThrusterPairMovesTheVehicleAlongItsDirection) {
  const Model model = test::load_test_model("paper_uvms");
  // pairs of the default layout: horizontal (x), vertical (z), lateral (y)
  const int pairs[3][2] = {{0, 1}, {2, 3}, {4, 5}};
  const int axis[3] = {0, 2, 1};
  for (int p = 0; p < 3; ++p) {
    Plant plant(model, ActuatorSettings{}, ideal_sensors(), case1_start(model), Vec3::Zero(), 1);
    Eigen::VectorXd v = Eigen::VectorXd::Zero(6);
    v[pairs[p][0]] = v[pairs[p][1]] = 3.0;
    plant.thrusters().set_voltages(v);

    // the initial acceleration the held wrench gives, from the plant's own dynamics
    Data data(plant.model());
    Eigen::VectorXd u = Eigen::VectorXd::Zero(model.nv());
    u.head<6>() = plant.thrusters().base_wrench(Mat3::Identity());
    forward_dynamics_crba(plant.model(), data, plant.state(), Eigen::VectorXd::Zero(model.nv()));
    u.tail(model.njoints()) = data.bias.tail(model.njoints());  // the servos' holding torques
    const double a0 = forward_dynamics(plant.model(), data, plant.state(), u)[axis[p]];
    EXPECT_GT(a0, 0.0);

    for (int k = 0; k < 200; ++k) plant.step(1e-3);
    const Vec3 velocity = plant.state().zeta.head<3>();
    const Vec3 displacement = plant.state().r0;
    // along the thrust, and with about the impulse the initial acceleration predicts
    EXPECT_GT(velocity[axis[p]], 0.0) << "pair " << p;
    EXPECT_GT(velocity[axis[p]] / velocity.norm(), 0.99) << "pair " << p;
    EXPECT_GT(displacement[axis[p]] / displacement.norm(), 0.99) << "pair " << p;
    EXPECT_NEAR(velocity[axis[p]], a0 * 0.2, 0.05 * a0 * 0.2) << "pair " << p;
  }
}

TEST(Plant, StepRecordsTheActuatorOutputsAtItsStart) {
  const Model model = test::load_test_model("paper_uvms");
  Plant plant(model, ActuatorSettings{}, ideal_sensors(), case1_start(model), Vec3::Zero(), 1);
  EXPECT_EQ(plant.applied_input(), Eigen::VectorXd::Zero(model.nv()));
  // the sensors have sampled the initial state
  EXPECT_EQ(plant.sensors().measurement().t, 0.0);
  EXPECT_TRUE(plant.sensors().measurement().new_tracker_sample);
  EXPECT_EQ(plant.sensors().measurement().joint_angles, model.reference_angles);

  Eigen::VectorXd v(6);
  v << 2.0, -3.0, 4.0, 1.0, -2.5, 3.5;
  plant.thrusters().set_voltages(v);
  Eigen::VectorXd cmd = Eigen::VectorXd::Constant(model.njoints(), 0.2);
  plant.servos().set_velocity_commands(cmd);
  const Mat3 R = plant.state().q0.toRotationMatrix();
  const Vec6 wrench = plant.thrusters().base_wrench(R);
  plant.step(1e-3);
  EXPECT_EQ(plant.applied_input().head<6>(), wrench);
  EXPECT_EQ(plant.applied_input().tail(model.njoints()), plant.servos().last_torques());
  EXPECT_EQ(plant.sensors().measurement().t, plant.time());
}

TEST(Plant, OwnsItsModelWithTheGivenCurrent) {
  const Model model = test::load_test_model("paper_uvms");
  Plant plant(model, ActuatorSettings{}, ideal_sensors(), case1_start(model), Vec3(0.1, 0, 0), 1);
  EXPECT_EQ(plant.model().environment.current, Vec3(0.1, 0, 0));
  EXPECT_EQ(model.environment.current, Vec3::Zero());
  // the current drags the vehicle downstream
  for (int k = 0; k < 500; ++k) plant.step(1e-3);
  EXPECT_GT(plant.state().zeta[0], 0.0);
  EXPECT_THROW(Plant(model, ActuatorSettings{}, ideal_sensors(), State(), Vec3::Zero(), 1),
               std::invalid_argument);
}

// how the joints are driven in actuated_run: velocity mode, or torque mode with every servo but
// the first (a shoulder, driven by its torque command) holding its joint (a stuck servo: its
// velocity loop runs at zero command)
enum class Joints { velocity, torque_with_holds };

// the state after 0.4 s of steps h with `method`, the actuators in the loop (thrust lag, servos);
// `smooth`: every step must stay clear of the servos' torque clamps (for an order of accuracy)
Eigen::VectorXd actuated_run(const Model& model, Integrator method, double h, bool smooth = true,
                             Joints joints = Joints::velocity) {
  ActuatorSettings actuators;
  actuators.thruster_time_constant = 0.05;
  State start = case1_start(model);
  const Eigen::VectorXd rates = Eigen::VectorXd::LinSpaced(model.njoints(), -0.1, 0.1);
  start.zeta << 0.05, 0.02, -0.01, 0.1, -0.15, 0.2, rates;
  Eigen::VectorXd volts(6);
  volts << 2.0, -3.0, 4.0, 1.5, -2.5, 3.5;
  Plant plant(model, actuators, ideal_sensors(), start, Vec3::Zero(), 1);
  plant.thrusters().set_voltages(volts);
  if (joints == Joints::velocity) {
    plant.servos().set_velocity_commands(rates);
  } else {
    plant.servos().set_torque_commands(Eigen::VectorXd::Constant(model.njoints(), 0.1));
    for (int j = 1; j < model.njoints(); ++j) plant.servos().hold(j);
  }
  const int steps = static_cast<int>(std::lround(0.4 / h));
  for (int k = 0; k < steps; ++k) {
    plant.step(h, method);
    for (int j = 0; j < model.njoints(); ++j) {
      if (smooth) EXPECT_FALSE(plant.servos().saturated()[j]);
    }
  }
  if (smooth) EXPECT_EQ(plant.refined_steps(), 0);
  Eigen::VectorXd y(3 + 4 + 2 * model.njoints() + 6);
  y << plant.state().r0, plant.state().q0.coeffs(), plant.state().phi, plant.state().zeta;
  return y;
}

// the error against a run at h_reference falls by a ratio in [lo, hi] per halving of h
void expect_error_ratios(Integrator method, double h_reference, double lo, double hi) {
  Model model = test::load_test_model("paper_uvms");
  model.effects.drag = false;
  const Eigen::VectorXd reference = actuated_run(model, method, h_reference);
  double previous = 0.0;
  for (const double h : {0.4 / 64, 0.4 / 128, 0.4 / 256}) {
    const double error = (actuated_run(model, method, h) - reference).norm();
    if (previous > 0.0) {
      EXPECT_GT(previous / error, lo) << "h = " << h;
      EXPECT_LT(previous / error, hi) << "h = " << h;
    }
    previous = error;
  }
}

// thrust fixed in the turning vehicle, the servos' PI loops on the joint rates and the thrust lag
// all act at every stage: halving h divides the error by about 2⁴ with RK4, 2⁶ with RK6 (drag
// off: |w| w is only C¹ where a flow component changes sign, which would blur the order)
TEST(Plant, StepIsFourthOrderWithTheActuatorsInTheLoop) {
  expect_error_ratios(Integrator::rk4, 0.4 / 4096, 14.0, 20.0);  // 2⁴
}

TEST(Plant, StepIsSixthOrderWithRk6) {
  expect_error_ratios(Integrator::rk6, 0.4 / 2048, 50.0, 80.0);  // 2⁶
}

// The exponential methods keep RK4's order with the servos' linear part taken exactly: the ratio
// tends to 2⁴ as h shrinks. Cox and Matthews' ETDRK4 approaches it from below (it loses some of
// its order on stiff problems; Hochbruck and Ostermann, SIAM J. Numer. Anal. 43, 2005): better
// than third order (2³) here. Hochbruck and Ostermann's exprk4 has stiff order 4.
TEST(Plant, StepIsFourthOrderWithEtdrk4) {
  expect_error_ratios(Integrator::etdrk4, 0.4 / 4096, 11.0, 20.0);
}

TEST(Plant, StepIsFourthOrderWithExprk4) {
  expect_error_ratios(Integrator::exprk4, 0.4 / 4096, 13.0, 20.0);
}

// at half the controller period the servos' stiff mode (|λ| h ≈ 3, beyond RK4's stability
// interval) leaves RK4 far off, while the exponential methods stay close to a fine run
TEST(Plant, ExponentialMethodsStayAccurateWhereTheServosLimitRk4) {
  Model model = test::load_test_model("paper_uvms");
  model.effects.drag = false;
  const Eigen::VectorXd reference = actuated_run(model, Integrator::rk4, 0.4 / 4096);
  const double h = 0.025;
  const double rk4 = (actuated_run(model, Integrator::rk4, h, false) - reference).norm();
  for (const Integrator method : {Integrator::etdrk4, Integrator::exprk4}) {
    const double error = (actuated_run(model, method, h, false) - reference).norm();
    EXPECT_LT(error, 1e-4) << integrator_name(method);
    EXPECT_GT(rk4, 20.0 * error) << integrator_name(method);
  }
}

// the same with torque commands and some servos holding their joints: the held joints' velocity
// loops are the stiff part the exponential methods take exactly
TEST(Plant, ExponentialMethodsTakeHeldServosInTorqueModeExactly) {
  Model model = test::load_test_model("paper_uvms");
  model.effects.drag = false;
  const Eigen::VectorXd reference =
      actuated_run(model, Integrator::rk4, 0.4 / 4096, false, Joints::torque_with_holds);
  const double h = 0.025;
  const double rk4 =
      (actuated_run(model, Integrator::rk4, h, false, Joints::torque_with_holds) - reference)
          .norm();
  for (const Integrator method : {Integrator::etdrk4, Integrator::exprk4}) {
    const double error =
        (actuated_run(model, method, h, false, Joints::torque_with_holds) - reference).norm();
    EXPECT_LT(error, 1e-4) << integrator_name(method);
    EXPECT_GT(rk4, 20.0 * error) << integrator_name(method);
  }
}

// with no damping declared (torque mode, no servo holding), the exponential methods are RK4,
// digit for digit
TEST(Plant, ExponentialMethodsWithoutDampingAreRk4) {
  const Model model = test::load_test_model("paper_uvms");
  auto run = [&](Integrator method) {
    Plant plant(model, ActuatorSettings{}, ideal_sensors(), case1_start(model), Vec3::Zero(), 1);
    plant.servos().set_torque_commands(Eigen::VectorXd::Constant(model.njoints(), 0.1));
    for (int k = 0; k < 50; ++k) plant.step(0.01, method);
    return plant.state();
  };
  const State a = run(Integrator::rk4);
  for (const Integrator method : {Integrator::etdrk4, Integrator::exprk4}) {
    const State b = run(method);
    EXPECT_EQ(a.zeta, b.zeta) << integrator_name(method);
    EXPECT_EQ(a.phi, b.phi) << integrator_name(method);
    EXPECT_EQ(a.r0, b.r0) << integrator_name(method);
  }
}

// a step in which a servo's torque clamp switches is done again in substeps: it ends where
// kClampSubsteps steps of h / kClampSubsteps end; a step with no clamp switch does not
TEST(Plant, AStepInWhichAServoClampSwitchesIsDoneInSubsteps) {
  const Model model = test::load_test_model("paper_uvms");
  const int n = Plant::kClampSubsteps;
  auto commanded = [&](const Eigen::VectorXd& cmd) {
    Plant plant(model, ActuatorSettings{}, ideal_sensors(), case1_start(model), Vec3::Zero(), 1);
    plant.thrusters().set_voltages(Eigen::VectorXd::Zero(6));
    plant.servos().set_velocity_commands(cmd);
    return plant;
  };
  // a rate step on the first joint that its servo meets with 30 % more than its torque limit:
  // clamped at first, released once the joint has sped up
  Plant probe = commanded(Eigen::VectorXd::Zero(model.njoints()));
  const double limit = probe.servos().torque_limits()[0];
  const double holding = probe.servos().ki()[0] * probe.servos().integral()[0];
  Eigen::VectorXd cmd = Eigen::VectorXd::Zero(model.njoints());
  cmd[0] = (1.3 * limit - holding) / probe.servos().kp()[0];
  // when the clamp releases, found with short steps
  probe = commanded(cmd);
  double release = 0.0;
  for (int k = 0; k < 10000 && release == 0.0; ++k) {
    probe.step(1e-5);
    if (!probe.servos().saturated()[0]) release = probe.time();
  }
  ASSERT_GT(release, 1e-4);

  // one step over the release against the substeps it should be done in
  const double h = 2.0 * release;
  Plant one = commanded(cmd), many = commanded(cmd), plain = commanded(cmd);
  many.set_refine_clamp_switches(false);
  plain.set_refine_clamp_switches(false);
  one.step(h);
  EXPECT_TRUE(one.servos().saturated()[0]);  // clamped at the step's start
  EXPECT_EQ(one.refined_steps(), 1);
  for (int k = 0; k < n; ++k) many.step(h / n);
  EXPECT_LT((one.state().zeta - many.state().zeta).norm(), 1e-12);
  EXPECT_LT((one.state().phi - many.state().phi).norm(), 1e-12);
  EXPECT_LT((one.servos().integral() - many.servos().integral()).norm(), 1e-12);
  // and far more accurate than the plain step over the kink
  plain.step(h);
  EXPECT_EQ(plain.refined_steps(), 0);
  Plant fine = commanded(cmd);
  for (int k = 0; k < 1000; ++k) fine.step(h / 1000);
  const double refined_error = (one.state().zeta - fine.state().zeta).norm();
  const double plain_error = (plain.state().zeta - fine.state().zeta).norm();
  EXPECT_LT(refined_error, 0.01 * plain_error) << refined_error << " vs " << plain_error;

  // a command well inside the limit: one step is one step
  cmd[0] *= 0.1;
  Plant calm = commanded(cmd), calm_many = commanded(cmd);
  calm_many.set_refine_clamp_switches(false);
  calm.step(h);
  for (int k = 0; k < n; ++k) calm_many.step(h / n);
  EXPECT_EQ(calm.refined_steps(), 0);
  EXPECT_GT((calm.state().zeta - calm_many.state().zeta).norm(), 1e-12);
}

TEST(Plant, RefusesAnInitialStateOfAnotherModelNamingTheSizes) {
  const Model model = test::load_test_model("paper_uvms");
  const Model other = test::load_test_model("single_arm_5dof");
  try {
    Plant plant(model, ActuatorSettings{}, SensorSettings{}, State(other), Vec3::Zero(), 1);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("5 joint angles and 11 velocities"), std::string::npos) << what;
    EXPECT_NE(what.find("njoints = 6 and nv = 12"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace uvms
