// Argument checks in every build type (house style "Errors"): each public algorithm refuses a
// state or input of the wrong size and a Data that does not fit its model (Model::check), with a
// message that names the function and the argument. Every check is exercised here, so that a
// check removed fails a test.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_models.hpp"
#include "test_util.hpp"
#include "uvms/control/kinematic_controller.hpp"
#include "uvms/control/rac_controller.hpp"
#include "uvms/control/thruster_allocation.hpp"
#include "uvms/dynamics/forward_dynamics.hpp"
#include "uvms/dynamics/inverse_dynamics.hpp"
#include "uvms/dynamics/mass_matrix.hpp"
#include "uvms/hydrodynamics/external_forces.hpp"
#include "uvms/kinematics/kinematics.hpp"
#include "uvms/momentum/momentum.hpp"
#include "uvms/scenario/scenario.hpp"
#include "uvms/simulation/integrator.hpp"
#include "uvms/simulation/sensors.hpp"

namespace uvms {
namespace {

// the message of the std::invalid_argument that `call` throws ("" if it throws none)
std::string invalid_argument_message(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// the model with one more link at the end of its last arm, a copy of that arm's last link
Model with_extra_joint(const Model& model) {
  Model m = model;
  const int last = m.nbodies() - 1;
  Body body = m.bodies[last];
  body.name += "_extra";
  body.parent = last;
  Joint joint = m.joints.back();
  joint.name += "_extra";
  joint.body = last + 1;
  joint.origin_xyz = m.bodies[last].tip;
  m.bodies.push_back(body);
  m.joints.push_back(joint);
  ++m.arms.back().njoints;
  m.reference_angles = Eigen::VectorXd::Zero(m.njoints());
  validate(m);
  return m;
}

// One public algorithm and the arguments it checks. `call` runs it on (model, data, state, v),
// v being its vector argument (u, ζ̇) of size nv where it has one.
struct Algorithm {
  std::string name;
  bool reads_phi, reads_zeta, reads_vector;
  std::function<void(const Model&, Data&, const State&, const Eigen::VectorXd&)> call;
};

std::vector<Algorithm> algorithms() {
  using V = Eigen::VectorXd;
  return {
      {"forward_kinematics", true, false, false,
       [](const Model& m, Data& d, const State& s, const V&) { forward_kinematics(m, d, s); }},
      {"forward_velocities", false, true, false,
       [](const Model& m, Data& d, const State& s, const V&) { forward_velocities(m, d, s); }},
      {"arm_jacobians", false, false, false,
       [](const Model& m, Data& d, const State&, const V&) {
         Mat6 A;
         Eigen::MatrixXd B(6, m.arms[0].njoints);
         arm_jacobians(m, d, 0, A, B);
       }},
      {"body_inertias", false, false, false,
       [](const Model& m, Data& d, const State&, const V&) { body_inertias(m, d); }},
      {"momentum_matrices", false, false, false,
       [](const Model& m, Data& d, const State&, const V&) { momentum_matrices(m, d); }},
      {"momentum", false, false, false,
       [](const Model& m, Data& d, const State&, const V&) { momentum(m, d); }},
      {"kinetic_energy", false, false, false,
       [](const Model& m, Data& d, const State&, const V&) { kinetic_energy(m, d); }},
      {"external_forces", false, false, false,
       [](const Model& m, Data& d, const State&, const V&) { external_forces(m, d); }},
      {"resultant_external_wrench", false, false, false,
       [](const Model& m, Data& d, const State&, const V&) { resultant_external_wrench(m, d); }},
      {"drag_power", false, false, false,
       [](const Model& m, Data& d, const State&, const V&) { drag_power(m, d); }},
      {"mass_matrix", false, false, false,
       [](const Model& m, Data& d, const State&, const V&) { mass_matrix(m, d); }},
      {"bias_pass", false, false, false,
       [](const Model& m, Data& d, const State&, const V&) { bias_pass(m, d); }},
      {"rnea_pass", false, false, true,
       [](const Model& m, Data& d, const State&, const V& v) { rnea_pass(m, d, v); }},
      {"articulated_bodies", false, false, true,
       [](const Model& m, Data& d, const State&, const V& v) { articulated_bodies(m, d, v); }},
      {"inverse_dynamics", true, true, true,
       [](const Model& m, Data& d, const State& s, const V& v) { inverse_dynamics(m, d, s, v); }},
      {"forward_dynamics", true, true, true,
       [](const Model& m, Data& d, const State& s, const V& v) { forward_dynamics(m, d, s, v); }},
      {"forward_dynamics_crba", true, true, true,
       [](const Model& m, Data& d, const State& s, const V& v) {
         forward_dynamics_crba(m, d, s, v);
       }},
      {"rk_step", true, true, true,
       [](const Model& m, Data& d, const State& s, const V& v) {
         RkWorkspace work(m);
         State x = s;
         rk4_step(m, d, work, x, v, 1e-3);
       }},
  };
}

class ArgumentChecks : public ::testing::Test {
 protected:
  void SetUp() override {
    std::mt19937 rng(41);
    state = test::random_state(model, rng);
    v = test::random_input(model, rng);
    // every stage an algorithm needs is in data
    forward_dynamics_crba(model, data, state, v);
  }

  const Model model = test::load_test_model("paper_uvms");
  Data data{model};
  State state;
  Eigen::VectorXd v;
};

TEST_F(ArgumentChecks, EveryAlgorithmRunsOnFittingArguments) {
  for (const Algorithm& a : algorithms()) {
    EXPECT_NO_THROW(a.call(model, data, state, v)) << a.name;
  }
}

TEST_F(ArgumentChecks, ModelCheckAcceptsItsOwnDataAndACopysData) {
  EXPECT_TRUE(model.check(data));
  const Model copy = model;
  EXPECT_TRUE(copy.check(data));
  // what Data caches nothing of may change freely
  Model edited = model;
  edited.environment.current = Vec3(0.3, 0.0, 0.0);
  edited.effects.drag = false;
  edited.thrusters.pop_back();
  EXPECT_TRUE(edited.check(data));
}

TEST_F(ArgumentChecks, EveryAlgorithmRefusesTheDataOfAnotherModel) {
  const Model other = test::load_test_model("single_arm_5dof");
  Data other_data(other);
  ASSERT_FALSE(model.check(other_data));
  ASSERT_FALSE(other.check(data));
  for (const Algorithm& a : algorithms()) {
    const std::string what = invalid_argument_message([&] { a.call(model, other_data, state, v); });
    EXPECT_TRUE(starts_with(what, a.name + ": data does not fit the model: data was built for " +
                                      std::to_string(other.nbodies()) + " bodies"))
        << a.name << ": " << what;
  }
}

TEST_F(ArgumentChecks, EveryAlgorithmRefusesDataBuiltBeforeAJointWasAdded) {
  Model grown = model;
  Data stale(grown);
  grown = with_extra_joint(grown);
  std::mt19937 rng(42);
  const State s = test::random_state(grown, rng);
  const Eigen::VectorXd u = test::random_input(grown, rng);
  ASSERT_FALSE(grown.check(stale));
  for (const Algorithm& a : algorithms()) {
    const std::string what = invalid_argument_message([&] { a.call(grown, stale, s, u); });
    EXPECT_EQ(what, a.name + ": data does not fit the model: data was built for 7 bodies, 6 " +
                        "joints, 2 arms, the model has 8 bodies, 7 joints, 2 arms; build a new " +
                        "Data(model)")
        << a.name;
    // with a Data of its own the grown model runs
    Data fresh(grown);
    forward_dynamics_crba(grown, fresh, s, u);
    EXPECT_NO_THROW(a.call(grown, fresh, s, u)) << a.name;
  }
}

TEST_F(ArgumentChecks, EveryAlgorithmRefusesDataBuiltBeforeTheTreeChanged) {
  // the second arm hung from the first arm's first link: same counts, another tree
  Model rewired = model;
  const int first_of_arm1 = rewired.joints[rewired.arms[1].first_joint].body;
  ASSERT_EQ(rewired.bodies[first_of_arm1].parent, 0);
  rewired.bodies[first_of_arm1].parent = 1;
  ASSERT_FALSE(rewired.check(data));
  for (const Algorithm& a : algorithms()) {
    const std::string what = invalid_argument_message([&] { a.call(rewired, data, state, v); });
    EXPECT_EQ(what, a.name + ": data does not fit the model: body " +
                        std::to_string(first_of_arm1) +
                        "'s parent is 1, data was built with 0; build a new Data(model)")
        << a.name;
  }
}

TEST_F(ArgumentChecks, AlgorithmsRefuseAStateOfTheWrongSize) {
  State short_phi = state;
  short_phi.phi.resize(model.njoints() - 1);
  State long_zeta = state;
  long_zeta.zeta.resize(model.nv() + 1);
  for (const Algorithm& a : algorithms()) {
    const std::string phi_what =
        invalid_argument_message([&] { a.call(model, data, short_phi, v); });
    const std::string zeta_what =
        invalid_argument_message([&] { a.call(model, data, long_zeta, v); });
    if (a.reads_phi) {
      EXPECT_EQ(phi_what, a.name + ": state.phi has 5 entries, the model needs njoints = 6");
    } else {
      EXPECT_EQ(phi_what, "") << a.name;
    }
    if (a.reads_zeta) {
      EXPECT_EQ(zeta_what, a.name + ": state.zeta has 13 entries, the model needs nv = 12");
    } else {
      EXPECT_EQ(zeta_what, "") << a.name;
    }
  }
}

TEST_F(ArgumentChecks, AlgorithmsRefuseAnInputOfTheWrongSize) {
  const Eigen::VectorXd short_v = v.head(model.nv() - 1);
  const std::string names[] = {"zeta_dot", "u"};
  for (const Algorithm& a : algorithms()) {
    const std::string what = invalid_argument_message([&] { a.call(model, data, state, short_v); });
    if (!a.reads_vector) {
      EXPECT_EQ(what, "") << a.name;
      continue;
    }
    const std::string arg =
        a.name == "rnea_pass" || a.name == "inverse_dynamics" ? "zeta_dot" : "u";
    EXPECT_EQ(what, a.name + ": " + arg + " has 11 entries, the model needs nv = 12");
  }
}

TEST_F(ArgumentChecks, ArmJacobiansRefuseABadArmOrB) {
  Mat6 A;
  Eigen::MatrixXd B(6, model.arms[0].njoints);
  EXPECT_EQ(invalid_argument_message([&] { arm_jacobians(model, data, 2, A, B); }),
            "arm_jacobians: arm = 2 is out of range, the model has narms = 2");
  EXPECT_EQ(invalid_argument_message([&] { arm_jacobians(model, data, -1, A, B); }),
            "arm_jacobians: arm = -1 is out of range, the model has narms = 2");
  Eigen::MatrixXd narrow(6, model.arms[0].njoints - 1);
  EXPECT_EQ(invalid_argument_message([&] { arm_jacobians(model, data, 0, A, narrow); }),
            "arm_jacobians: B has 2 columns, the arm needs njoints = 3");
  Eigen::MatrixXd flat(3, model.arms[0].njoints);
  EXPECT_EQ(invalid_argument_message([&] { arm_jacobians(model, data, 0, A, flat); }),
            "arm_jacobians: B has 3 rows, a twist needs rows = 6");
}

TEST_F(ArgumentChecks, RkStepRefusesAWorkspaceOrAuxiliaryStatesOfTheWrongSize) {
  const Model other = test::load_test_model("single_arm_5dof");
  RkWorkspace other_work(other);
  State x = state;
  EXPECT_EQ(invalid_argument_message([&] { rk4_step(model, data, other_work, x, v, 1e-3); }),
            "rk_step: work.u[0] has 11 entries, the model needs nv = 12");
  // a workspace for the servos' integrals, stepped with none
  RkWorkspace servo_work(model, model.njoints());
  EXPECT_EQ(invalid_argument_message([&] { rk4_step(model, data, servo_work, x, v, 1e-3); }),
            "rk_step: aux has 0 entries, the workspace needs naux = 6");
}

TEST_F(ArgumentChecks, SensorsRefuseAStateOfTheWrongSize) {
  Sensors sensors(model, SensorSettings{}, 1);
  State short_phi = state;
  short_phi.phi.resize(model.njoints() - 1);
  EXPECT_EQ(invalid_argument_message([&] { sensors.sample(0.0, short_phi); }),
            "Sensors::sample: true_state.phi has 5 entries, the model needs njoints = 6");
  State short_zeta = state;
  short_zeta.zeta.resize(model.nv() - 1);
  EXPECT_EQ(invalid_argument_message([&] { sensors.sample(0.0, short_zeta); }),
            "Sensors::sample: true_state.zeta has 11 entries, the model needs nv = 12");
  EXPECT_NO_THROW(sensors.sample(0.0, state));
}

TEST_F(ArgumentChecks, ThrusterAllocationRefusesCommandsOfTheWrongSize) {
  const ThrusterAllocation allocation(model, ControllerSettings::DeadBand::kNearest);
  const int nt = allocation.nthrusters();
  ControlCommand cmd(model.njoints(), nt);
  EXPECT_NO_THROW(allocation.allocate(Vec6::Zero(), Mat3::Identity(), cmd));
  ControlCommand few(model.njoints(), nt - 1);
  EXPECT_EQ(
      invalid_argument_message([&] { allocation.allocate(Vec6::Zero(), Mat3::Identity(), few); }),
      "ThrusterAllocation::allocate: cmd.voltages has " + std::to_string(nt - 1) +
          " entries, the model needs nthrusters = " + std::to_string(nt));
  cmd.thruster_saturated.pop_back();
  EXPECT_EQ(
      invalid_argument_message([&] { allocation.allocate(Vec6::Zero(), Mat3::Identity(), cmd); }),
      "ThrusterAllocation::allocate: cmd.thruster_saturated has " + std::to_string(nt - 1) +
          " entries, the model needs nthrusters = " + std::to_string(nt));
  EXPECT_EQ(invalid_argument_message(
                [&] { allocation.wrench(Eigen::VectorXd::Zero(nt + 1), Mat3::Identity()); }),
            "ThrusterAllocation::wrench: thrusts has " + std::to_string(nt + 1) +
                " entries, the model needs nthrusters = " + std::to_string(nt));
}

TEST(ArgumentChecksControllers, UpdateRefusesAMeasurementOfTheWrongSize) {
  const Scenario sc = load_scenario("case1");
  Data data(sc.model);
  State x0(sc.model);
  x0.phi = sc.joint_angles;
  forward_kinematics(sc.model, data, x0);
  const TipTrajectory trajectory(data.tip_position, sc.trajectory);
  RacController rac(sc.model, sc.controller, trajectory, sc.base_position, sc.base_rpy);
  KinematicController kinematic(sc.model, sc.controller, trajectory, sc.base_position, sc.base_rpy);
  Measurement good;
  good.base_position = sc.base_position;
  good.base_rpy = sc.base_rpy;
  good.joint_angles = sc.joint_angles;
  good.joint_velocities = Eigen::VectorXd::Zero(sc.model.njoints());
  Measurement few_angles = good;
  few_angles.joint_angles.resize(sc.model.njoints() - 1);
  Measurement many_rates = good;
  many_rates.joint_velocities.resize(sc.model.njoints() + 1);
  const std::string nj = std::to_string(sc.model.njoints());
  const std::string fewer = std::to_string(sc.model.njoints() - 1);
  const std::string more = std::to_string(sc.model.njoints() + 1);
  for (Controller* c : {static_cast<Controller*>(&rac), static_cast<Controller*>(&kinematic)}) {
    const std::string name = c == &rac ? "RacController::update" : "KinematicController::update";
    EXPECT_EQ(invalid_argument_message([&] { c->update(few_angles, 0, 0.0); }),
              name + ": m.joint_angles has " + fewer + " entries, the model needs njoints = " + nj);
    EXPECT_EQ(
        invalid_argument_message([&] { c->update(many_rates, 0, 0.0); }),
        name + ": m.joint_velocities has " + more + " entries, the model needs njoints = " + nj);
    EXPECT_NO_THROW(c->update(good, 0, 0.0)) << name;
  }
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(sc.model.njoints() + 1);
  EXPECT_EQ(invalid_argument_message([&] { kinematic.inverse_kinematics(0.0, phi); }),
            "KinematicController::inverse_kinematics: phi has " + more +
                " entries, the model needs njoints = " + nj);
}

}  // namespace
}  // namespace uvms
