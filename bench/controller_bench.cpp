// Speed of the controller's tick on case 1: RAC's update (measurement to thruster voltages and
// joint commands) and its singularity-robust inverse alone. Run: build/bench/uvms_bench.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <vector>

#include "uvms/control/rac_controller.hpp"
#include "uvms/control/sr_inverse.hpp"
#include "uvms/control/trajectory.hpp"
#include "uvms/kinematics/kinematics.hpp"
#include "uvms/scenario/scenario.hpp"
#include "uvms/simulation/plant.hpp"

namespace {

// case 1's first 2 s: the sensor readings at each of its 40 ticks, replayed to the controller
struct ControllerFixture {
  uvms::Scenario sc = uvms::load_scenario("case1");
  std::vector<uvms::Measurement> measurements;
  std::unique_ptr<uvms::TipTrajectory> trajectory;

  ControllerFixture() {
    uvms::State x0(sc.model);
    x0.phi = sc.joint_angles;
    uvms::Data data(sc.model);
    uvms::forward_kinematics(sc.model, data, x0);
    trajectory = std::make_unique<uvms::TipTrajectory>(data.tip_position, sc.trajectory);
    uvms::Plant plant(sc.model, sc.actuators, sc.sensors, x0, sc.current, sc.seed);
    uvms::RacController rac(sc.model, sc.controller, *trajectory, sc.base_position, sc.base_rpy);
    const int steps = static_cast<int>(std::lround(sc.controller.period / sc.step));
    for (int k = 0; k < 40; ++k) {
      measurements.push_back(plant.sensors().measurement());
      const uvms::ControlCommand& cmd =
          rac.update(measurements.back(), k, k * sc.controller.period);
      plant.thrusters().set_voltages(cmd.voltages);
      plant.servos().set_velocity_commands(cmd.joint);
      for (int n = 0; n < steps; ++n) plant.step(sc.step, sc.integrator);
    }
  }
};

ControllerFixture& fixture() {
  static ControllerFixture f;
  return f;
}

void BM_RacControllerUpdate(benchmark::State& st) {
  ControllerFixture& f = fixture();
  const uvms::Scenario& sc = f.sc;
  uvms::RacController rac(sc.model, sc.controller, *f.trajectory, sc.base_position, sc.base_rpy);
  int k = 0;
  for (auto _ : st) {
    const int tick = k++ % static_cast<int>(f.measurements.size());
    benchmark::DoNotOptimize(&rac.update(f.measurements[tick], tick, tick * sc.controller.period));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_RacControllerUpdate);

// W as in RAC on case 1 (18 task rows, 12 coordinates), random but well-conditioned: by the
// normal equations (the default) and by the SVD (the fallback)
void sr_inverse(benchmark::State& st, uvms::SrInverse::Method method) {
  const Eigen::MatrixXd W = Eigen::MatrixXd::Random(18, 12);
  const Eigen::VectorXd b = Eigen::VectorXd::Random(18);
  Eigen::VectorXd x(12);
  uvms::SrInverse sr(18, 12, 1e-3, 1e-2);
  for (auto _ : st) {
    sr.solve(W, b, x, method);
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
}
void BM_SrInverse(benchmark::State& st) { sr_inverse(st, uvms::SrInverse::Method::kAuto); }
BENCHMARK(BM_SrInverse);
void BM_SrInverseSvd(benchmark::State& st) { sr_inverse(st, uvms::SrInverse::Method::kSvd); }
BENCHMARK(BM_SrInverseSvd);

}  // namespace
