// Our plant against MuJoCo on the same robot: the default model (12 DOF) exported with to_mjcf().
// Ours: forward dynamics and one RK4 step (h = 1 ms) with full hydrodynamics (added mass, strip
// and box drag, gravity, buoyancy). MuJoCo: mj_forward and mj_step (RK4, h = 1 ms), with its fluid
// model off (rigid bodies and gravity only) and on (the ellipsoid model on the box and cylinders,
// density 1000, viscosity 0). The same 64 random states and inputs as bench/dynamics_bench.cpp
// (plant_fixture.hpp), cycled. A summary with the ratios follows the table. Run:
// build/bench/uvms_mujoco_bench (see bench/README.md, "MuJoCo comparison").
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "plant_fixture.hpp"
#include "uvms/dynamics/forward_dynamics.hpp"
#include "uvms/io/mjcf_export.hpp"
#include "uvms/io/model_io.hpp"
#include "uvms/simulation/integrator.hpp"

namespace {

using uvms::bench::kStates;
constexpr double kStep = 1e-3;  // s

// MJCF text → mjModel through MuJoCo's virtual file system; throws with MuJoCo's message
mjModel* load_mjcf(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "model.xml";
  mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size()));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m || error[0] != '\0') throw std::runtime_error(std::string("MuJoCo: ") + error);
  return m;
}

// one MuJoCo copy of the robot, with the fixture's states in its coordinates
struct MujocoRobot {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::vector<Eigen::VectorXd> qpos, qvel, qfrc;  // per state

  ~MujocoRobot() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }

  // restores state k (a copy of 43 numbers, a few ns)
  void set(size_t k) {
    std::memcpy(d->qpos, qpos[k].data(), sizeof(double) * m->nq);
    std::memcpy(d->qvel, qvel[k].data(), sizeof(double) * m->nv);
    std::memcpy(d->qfrc_applied, qfrc[k].data(), sizeof(double) * m->nv);
  }
};

// the plant fixture (bench/plant_fixture.hpp), with the same states in MuJoCo's coordinates
struct Fixture : uvms::bench::PlantFixture {
  MujocoRobot mj[2];  // fluid off, on

  Fixture() {
    for (int fluid = 0; fluid < 2; ++fluid) {
      uvms::MjcfOptions options;
      options.fluid = fluid == 1;
      options.timestep = kStep;
      MujocoRobot& r = mj[fluid];
      r.m = load_mjcf(uvms::to_mjcf(model, options));
      r.d = mj_makeData(r.m);
      // exported in model order, so the joints' qpos and dofs follow the vehicle's in our order;
      // qvel = Tᵀ ζ and qfrc = Tᵀ u with T = blockdiag(E₃, R_0, E)
      // (tests/mujoco/mujoco_crosscheck_test.cpp derives T and checks the order)
      for (const uvms::State& s : states) {
        Eigen::VectorXd qpos(r.m->nq), qvel(r.m->nv);
        qpos << s.r0, s.q0.w(), s.q0.x(), s.q0.y(), s.q0.z(), s.phi;
        qvel = s.zeta;
        qvel.segment<3>(3) = s.q0.toRotationMatrix().transpose() * s.zeta.segment<3>(3);
        r.qpos.push_back(qpos);
        r.qvel.push_back(qvel);
      }
      for (int k = 0; k < kStates; ++k) {
        Eigen::VectorXd q = inputs[k];
        q.segment<3>(3) = states[k].q0.toRotationMatrix().transpose() * inputs[k].segment<3>(3);
        r.qfrc.push_back(q);
      }
    }
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_Uvms_ForwardDynamics(benchmark::State& st) {
  Fixture& f = fixture();
  uvms::bench::time_forward_dynamics(st, f, f.model);
}
BENCHMARK(BM_Uvms_ForwardDynamics);

void BM_Uvms_Rk4Step(benchmark::State& st) { uvms::bench::time_rk4_step(st, fixture(), kStep); }
BENCHMARK(BM_Uvms_Rk4Step);

// range(0): MuJoCo's fluid model off (0) or on (1)
void BM_Mujoco_Forward(benchmark::State& st) {
  MujocoRobot& r = fixture().mj[st.range(0)];
  size_t n = 0;
  for (auto _ : st) {
    r.set(n++ % kStates);
    mj_forward(r.m, r.d);
    benchmark::DoNotOptimize(r.d->qacc);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Mujoco_Forward)->ArgName("fluid")->Arg(0)->Arg(1);

void BM_Mujoco_StepRk4(benchmark::State& st) {
  MujocoRobot& r = fixture().mj[st.range(0)];
  size_t n = 0;
  for (auto _ : st) {
    r.set(n++ % kStates);
    mj_step(r.m, r.d);
    benchmark::DoNotOptimize(r.d->qpos);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Mujoco_StepRk4)->ArgName("fluid")->Arg(0)->Arg(1);

// the console table, then CPU time per call of each benchmark and the ratios to ours
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  // colours only on a terminal
  SummaryReporter() : ConsoleReporter(isatty(fileno(stdout)) ? OO_ColorTabular : OO_Tabular) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      // the median when repeated, else the one run
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (run.run_type != Run::RT_Iteration && !median) continue;
      std::string name = run.run_name.str();
      if (median || !ns_.count(name)) ns_[name] = run.GetAdjustedCPUTime() * unit_ns(run.time_unit);
    }
  }

  void Summary() const {
    auto get = [&](const char* name) {
      const auto it = ns_.find(name);
      return it == ns_.end() ? -1.0 : it->second;
    };
    const double fd = get("BM_Uvms_ForwardDynamics"), step = get("BM_Uvms_Rk4Step");
    std::printf(
        "\nsummary, CPU time per call, median of the repetitions (ratio = MuJoCo / uvms; > 1: uvms "
        "is faster):\n");
    std::printf("  uvms forward dynamics, full hydrodynamics   %9.3f us\n", fd * 1e-3);
    line("  mj_forward, fluid off                       ", get("BM_Mujoco_Forward/fluid:0"), fd);
    line("  mj_forward, fluid on (ellipsoid)            ", get("BM_Mujoco_Forward/fluid:1"), fd);
    std::printf("  uvms RK4 step, h = 1 ms, full hydrodynamics %9.3f us\n", step * 1e-3);
    line("  mj_step RK4, fluid off                      ", get("BM_Mujoco_StepRk4/fluid:0"), step);
    line("  mj_step RK4, fluid on (ellipsoid)           ", get("BM_Mujoco_StepRk4/fluid:1"), step);
  }

 private:
  static double unit_ns(benchmark::TimeUnit unit) {
    switch (unit) {
      case benchmark::kSecond:
        return 1e9;
      case benchmark::kMillisecond:
        return 1e6;
      case benchmark::kMicrosecond:
        return 1e3;
      default:
        return 1.0;
    }
  }
  static void line(const char* label, double ns, double ours) {
    if (ns < 0.0 || ours < 0.0) return;  // filtered out
    std::printf("%s%9.3f us   ratio %.2f\n", label, ns * 1e-3, ns / ours);
  }
  std::map<std::string, double> ns_;
};

}  // namespace

int main(int argc, char** argv) {
  uvms::bench::add_context();
  benchmark::AddCustomContext("mujoco", mj_versionString());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.Summary();
  benchmark::Shutdown();
  return 0;
}
