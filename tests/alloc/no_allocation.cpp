// The step functions allocate nothing after construction (house style "Real-time paths").
// This program counts every heap allocation, so it is built apart from the other tests: it
// replaces glibc's malloc family (Eigen takes its dynamic temporaries from std::malloc, not from
// operator new, so counting operator new alone misses them), and, under AddressSanitizer, whose
// own malloc must stay in place, the global operator new instead.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <new>

#include "test_models.hpp"
#include "test_util.hpp"
#include "uvms/control/command_replay.hpp"
#include "uvms/control/inverse_thrust.hpp"
#include "uvms/control/kinematic_controller.hpp"
#include "uvms/control/rac_controller.hpp"
#include "uvms/control/sr_inverse.hpp"
#include "uvms/dynamics/forward_dynamics.hpp"
#include "uvms/dynamics/inverse_dynamics.hpp"
#include "uvms/dynamics/mass_matrix.hpp"
#include "uvms/estimation/eskf.hpp"
#include "uvms/estimation/eskf_driver.hpp"
#include "uvms/hydrodynamics/external_forces.hpp"
#include "uvms/kinematics/kinematics.hpp"
#include "uvms/momentum/momentum.hpp"
#include "uvms/scenario/csv_stream.hpp"
#include "uvms/scenario/fault_reports.hpp"
#include "uvms/scenario/run_log.hpp"
#include "uvms/scenario/runner.hpp"
#include "uvms/scenario/scenario.hpp"
#include "uvms/simulation/integrator.hpp"
#include "uvms/simulation/navigation_sensors.hpp"
#include "uvms/simulation/plant.hpp"
#include "uvms/simulation/thrusters.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

#if defined(__SANITIZE_ADDRESS__)
#define UVMS_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define UVMS_ASAN 1
#endif
#endif

#ifndef UVMS_ASAN
// glibc's own entry points, which a program may wrap by defining the public names (glibc manual,
// "Replacing malloc"); operator new and Eigen's aligned_malloc both come here
extern "C" {
void* __libc_malloc(std::size_t n);
void* __libc_calloc(std::size_t count, std::size_t n);
void* __libc_realloc(void* p, std::size_t n);
void* __libc_memalign(std::size_t alignment, std::size_t n);
void __libc_free(void* p);

void* malloc(std::size_t n) {
  ++g_allocations;
  return __libc_malloc(n);
}
void* calloc(std::size_t count, std::size_t n) {
  ++g_allocations;
  return __libc_calloc(count, n);
}
void* realloc(void* p, std::size_t n) {
  ++g_allocations;
  return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
  ++g_allocations;
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) { return memalign(alignment, n); }
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  *out = memalign(alignment, n);
  return *out != nullptr ? 0 : ENOMEM;
}
void free(void* p) { __libc_free(p); }
}
#else
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  ++g_allocations;
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
#endif
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace uvms {
namespace {

class NoAllocation : public ::testing::TestWithParam<std::string> {};

TEST_P(NoAllocation, PlantStepFunctionsAllocateNothing) {
  const Model model = test::load_test_model(GetParam());
  Data data(model);
  RkWorkspace work(model);
  std::mt19937 rng(30);
  State state = test::random_state(model, rng);
  const Eigen::VectorXd u = test::random_input(model, rng);
  const Eigen::VectorXd zeta_dot = Eigen::VectorXd::Zero(model.nv());
  Mat6 A;
  Eigen::MatrixXd B(6, model.arms.empty() ? 0 : model.arms[0].njoints);

  const long before = g_allocations.load();
  for (int k = 0; k < 10; ++k) {
    forward_dynamics(model, data, state, u);
    forward_dynamics_crba(model, data, state, u);
    inverse_dynamics(model, data, state, zeta_dot);
    mass_matrix(model, data);
    momentum_matrices(model, data);
    momentum(model, data);
    external_forces(model, data);
    if (!model.arms.empty()) arm_jacobians(model, data, 0, A, B);
    rk4_step(model, data, work, state, u, 1e-3);
  }
  const long during = g_allocations.load() - before;
  EXPECT_EQ(during, 0);

  // the counter works: building a workspace allocates
  const long before_data = g_allocations.load();
  { Data another(model); }
  EXPECT_GT(g_allocations.load() - before_data, 0);
}

TEST_P(NoAllocation, PlantStepAllocatesNothing) {
  Model model = test::load_test_model(GetParam());
  std::mt19937 rng(31);
  State initial = test::random_state(model, rng, 0.1);
  ActuatorSettings actuators;
  actuators.thruster_time_constant = 0.05;  // exercise the lag
  SensorSettings sensors;
  sensors.tracker_latency = 0.04;  // and the tracker's latency queue
  sensors.encoder_resolution = 1e-3;
  {
    // The clamps must engage: a servo whose full-speed rate step stays below its torque limit
    // (the Alpha 5's 0.5 rad/s and 9 N m) gets a limit it reaches, a quarter of that step's
    // proportional torque. Only this test's copy of the model changes.
    const Plant probe(model, actuators, sensors, initial, Vec3::Zero(), 7);
    for (int j = 0; j < model.njoints(); ++j) {
      Joint& joint = model.joints[static_cast<std::size_t>(j)];
      const double reach = probe.servos().kp()[j] * joint.speed_limit;
      joint.torque_limit = std::min(joint.torque_limit, 0.25 * reach);
    }
  }
  Plant plant(model, actuators, sensors, initial, Vec3(0.01, 0.0, 0.0), 7);
  const ThrustCurve curve;
  const auto nthrusters = static_cast<Eigen::Index>(model.thrusters.size());
  Eigen::VectorXd voltages = Eigen::VectorXd::Zero(nthrusters);
  Eigen::VectorXd rates = Eigen::VectorXd::Constant(model.njoints(), 0.1);
  Eigen::VectorXd torques = Eigen::VectorXd::Constant(model.njoints(), 0.2);
  const Eigen::VectorXd fast = Eigen::VectorXd::Constant(model.njoints(), 6.0);

  const long before = g_allocations.load();
  for (int k = 0; k < 300; ++k) {
    // what a controller tick does to the actuators, then the step
    for (Eigen::Index i = 0; i < voltages.size(); ++i) {
      const double demand = 0.05 * (k % 40) - 0.5 + static_cast<double>(i);
      voltages[i] = thrust_to_voltage(curve, demand, ControllerSettings::DeadBand::kNearest);
    }
    plant.thrusters().set_voltages(voltages);
    if (k < 150) {
      // a rate step now and then that the servos meet at their torque limits: the steps in
      // which a clamp engages or releases are redone in substeps
      plant.servos().set_velocity_commands(k % 50 < 25 ? fast : rates);
    } else {
      plant.servos().set_torque_commands(torques);
    }
    constexpr Integrator methods[] = {Integrator::rk4, Integrator::rk6, Integrator::etdrk4,
                                      Integrator::exprk4};
    plant.step(1e-3, methods[k % 4]);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(plant.sensors().measurement().tracker_time, 0.0);
  EXPECT_GT(plant.refined_steps(), 0);
}

// the navigation sensors, the plant's acceleration they need, and the error-state filter's
// propagation and updates, after construction
TEST_P(NoAllocation, NavigationSensorsAndEskfAllocateNothing) {
  const Model model = test::load_test_model(GetParam());
  std::mt19937 rng(32);
  const State initial = test::random_state(model, rng, 0.1);
  SensorSettings tracker;
  tracker.tracker_dropouts = {{0.1, 0.15}};
  Plant plant(model, ActuatorSettings{}, tracker, initial, Vec3::Zero(), 7);
  const auto nthrusters = static_cast<Eigen::Index>(model.thrusters.size());
  plant.thrusters().set_voltages(Eigen::VectorXd::Constant(nthrusters, 2.0));
  NavigationSettings nav;
  nav.imu.enabled = nav.depth.enabled = nav.dvl.enabled = true;
  nav.imu.rate_hz = 400.0;
  nav.imu.latency = 0.01;
  nav.dvl.position = Vec3(0.2, 0.0, 0.1);
  nav.dvl.dropouts = {{0.05, 0.1}};
  const double h = 1e-3;
  NavigationSensors sensors(plant.model(), nav, 7, h);
  PlantAcceleration acc(plant);
  EskfSettings es;
  es.dvl_position = nav.dvl.position;
  EskfDriver driver(es);
  driver.reset(0.0, initial.r0, initial.zeta.head<3>(), initial.q0);
  Eskf& filter = driver.filter();
  sensors.sample(0.0, plant.state(), acc.start(), acc.end());

  const Eigen::VectorXd ahead = Eigen::VectorXd::Constant(nthrusters, 2.5);
  const Eigen::VectorXd astern = Eigen::VectorXd::Constant(nthrusters, -2.0);
  const long before = g_allocations.load();
  for (int k = 1; k <= 300; ++k) {
    if (k % 50 == 0) plant.thrusters().set_voltages(k % 100 ? ahead : astern);
    plant.step(h);
    acc.update(plant);
    sensors.sample(plant.time(), plant.state(), acc.start(), acc.end());
    driver.feed(plant.time(), sensors.imu(), &plant.sensors().measurement(), sensors.dvl(),
                sensors.depth());
    // and the filter's own calls
    filter.propagate(Vec3(0.01, 0.0, 0.0), Vec3(0.0, 0.0, -9.81), 1e-4);
    filter.update_pose(plant.state().r0, Vec3(0.0, 0.0, 0.0));
    filter.update_dvl(Vec3(0.0, 0.0, 0.0));
    filter.update_depth(plant.state().r0.z());
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(driver.pose_updates() + driver.dvl_updates() + driver.depth_updates(), 0);
}

TEST_P(NoAllocation, RunLogAppendAllocatesNothing) {
  const Model model = test::load_test_model(GetParam());
  // case 1's run: 40 s at T = 0.05 s, 801 ticks
  RunLog log(model, JointCommandUnit::kRate, 40.0, 0.05);
  const RunLog::Layout& l = log.layout();
  const long before = g_allocations.load();
  for (int k = 0; k < log.capacity(); ++k) {
    double* row = log.append();
    row[l.t] = k * 0.05;
    for (int i = 0; i < 6; ++i) row[l.thrust + i] = i;
    for (int a = 0; a < model.narms(); ++a) row[l.tip_err[a]] = 1e-3 * k;
    row[l.cond_W] = 10.0;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(log.rows(), 801);
}

// log.csv streamed during the run: pushing rows allocates nothing, nor does the writer thread
TEST_P(NoAllocation, CsvStreamPushAllocatesNothing) {
  const Model model = test::load_test_model(GetParam());
  RunLog log(model, JointCommandUnit::kRate, 40.0, 0.05);
  for (int k = 0; k < log.capacity(); ++k) log.append()[0] = k * 0.05;
  const std::string path = ::testing::TempDir() + "uvms_alloc_stream_" + GetParam() + ".csv";
  CsvStream csv(path, log.names());
  const long before = g_allocations.load();
  for (int k = 0; k < log.rows(); ++k) csv.push(log.row(k));
  csv.finish();
  EXPECT_EQ(g_allocations.load() - before, 0);
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(AllModels, NoAllocation, ::testing::ValuesIn(test::test_model_names()));
INSTANTIATE_TEST_SUITE_P(FossenModels, NoAllocation,
                         ::testing::ValuesIn(test::fossen_model_names()));

}  // namespace
}  // namespace uvms

namespace uvms {
namespace {

// the controller's update, after its first tick (which may size what it keeps), allocates
// nothing: RAC with both ṡ estimators and both joint modes, and the kinematic baseline
TEST(NoAllocation, ControllerUpdateAllocatesNothing) {
  const Scenario sc = load_scenario("case1");
  State x0(sc.model);
  x0.phi = sc.joint_angles;
  Plant plant(sc.model, sc.actuators, sc.sensors, x0, sc.current, sc.seed);
  Data data(sc.model);
  forward_kinematics(sc.model, data, x0);
  const TipTrajectory trajectory(data.tip_position, sc.trajectory);
  for (int variant = 0; variant < 4; ++variant) {
    ControllerSettings c = sc.controller;
    if (variant == 1) c.rac.sdot_estimator = RacSettings::SdotEstimator::kMomentumDifference;
    if (variant == 2) c.rac.joint_mode = RacSettings::JointMode::kTorque;
    std::unique_ptr<Controller> controller;
    if (variant == 3) {
      controller = std::make_unique<KinematicController>(sc.model, c, trajectory, sc.base_position,
                                                         sc.base_rpy);
    } else {
      controller =
          std::make_unique<RacController>(sc.model, c, trajectory, sc.base_position, sc.base_rpy);
    }
    controller->update(plant.sensors().measurement(), 0, 0.0);
    const long before = g_allocations.load();
    for (int k = 1; k < 20; ++k) {
      for (int n = 0; n < 50; ++n) plant.step(1e-3);
      controller->update(plant.sensors().measurement(), k, 0.05 * k);
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << "variant " << variant;
  }
}

// a run through every kind of fault, as the runner does it: the plant's faults take effect in its
// step, fault detection tells the controller (whose allocation is re-solved then), and the
// tracker's latency spike and dropout go through the sensors' queue, with nothing allocated
TEST(NoAllocation, ARunWithFaultsAllocatesNothing) {
  for (const char* mode : {"velocity", "torque"}) {
    const Scenario sc = load_scenario(
        "case1",
        {"duration=2", std::string("controller.rac.joint_mode=") + mode,
         "sensors.tracker_dropouts=[[0.3, 0.5]]",
         "faults=[{kind: thruster_lost, thruster: horizontal_port, time: 0.2, told: true}, "
         "{kind: thruster_stuck, thruster: vertical_fore, thrust: 2.0, time: 0.4, told: true, "
         "told_delay: 0.1}, {kind: thruster_stuck, thruster: lateral_top, thrust: 1.0, time: 0.4, "
         "told: false}, {kind: servo_stuck, joint: right_2, time: 0.6}, "
         "{kind: latency_spike, time: 0.7, end: 0.9, extra_latency: 0.2}]"});
    Plant plant(sc.model, sc.actuators, sc.sensors, initial_state(sc), sc.current, sc.seed,
                sc.faults);
    std::unique_ptr<Controller> controller = make_controller(sc);
    FaultReports reports(sc.faults);
    controller->update(plant.sensors().measurement(), 0, 0.0);
    const long before = g_allocations.load();
    const int steps_per_tick = static_cast<int>(std::lround(sc.controller.period / sc.step));
    for (int k = 1; k < 30; ++k) {
      const double t = k * sc.controller.period;
      for (int n = 0; n < steps_per_tick; ++n) plant.step(sc.step);
      reports.deliver(t, *controller);
      const ControlCommand& cmd = controller->update(plant.sensors().measurement(), k, t);
      plant.thrusters().set_voltages(cmd.voltages);
      if (cmd.joint_torque) {
        plant.servos().set_torque_commands(cmd.joint);
      } else {
        plant.servos().set_velocity_commands(cmd.joint);
      }
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << mode;
    // every fault took effect, and the two told ones were told
    EXPECT_EQ(reports.told(), 2);
    EXPECT_TRUE(plant.thrusters().failed(0));
    EXPECT_TRUE(plant.servos().held(sc.model.njoints() > 1 ? 1 : 0));
  }
}

// the singularity-robust inverse, by the normal equations and by the SVD
TEST(NoAllocation, SrInverseAllocatesNothing) {
  SrInverse sr(18, 12, 1e-3, 1e-2), undamped(18, 12, 0.0, 0.0);
  Eigen::MatrixXd W = Eigen::MatrixXd::Random(18, 12);
  const Eigen::VectorXd b = Eigen::VectorXd::Random(18);
  Eigen::VectorXd x(12);
  const long before = g_allocations.load();
  sr.solve(W, b, x);
  EXPECT_FALSE(sr.used_svd());
  sr.solve(W, b, x, SrInverse::Method::kSvd);
  W.col(11) = W.col(10);  // rank 11 with no damping: too ill-conditioned for the normal equations
  undamped.solve(W, b, x);
  EXPECT_TRUE(undamped.used_svd());
  EXPECT_EQ(g_allocations.load() - before, 0);
}

// replaying recorded commands (the step study's open-loop runs) allocates nothing either
TEST(NoAllocation, CommandReplayAllocatesNothing) {
  const Scenario sc = load_scenario("case1");
  std::unique_ptr<Controller> controller = make_controller(sc);
  State x0(sc.model);
  x0.phi = sc.joint_angles;
  Plant plant(sc.model, sc.actuators, sc.sensors, x0, sc.current, sc.seed);
  std::vector<ControlCommand> commands;
  for (int k = 0; k < 20; ++k) {
    commands.push_back(controller->update(plant.sensors().measurement(), k, 0.05 * k));
  }
  CommandReplay replay(commands);
  const long before = g_allocations.load();
  for (int k = 0; k < 20; ++k) {
    const ControlCommand& cmd = replay.update(plant.sensors().measurement(), k, 0.05 * k);
    plant.thrusters().set_voltages(cmd.voltages);
    plant.servos().set_velocity_commands(cmd.joint);
    for (int n = 0; n < 20; ++n) plant.step(2.5e-3);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace uvms
