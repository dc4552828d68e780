// uvms side by side with MuJoCo 4 and Pinocchio 4 as PyPI ships them (mujoco-core, libpinocchio),
// on the paper's robot and on robots of 6, 12, 24 and 48 DOF (bench/README.md, "MuJoCo 4 and
// Pinocchio 4"; scripts/bench-engines.sh installs the wheels, builds and runs this).
//
// The robots: the paper's vehicle with its two arms made of 0, 3, 9 or 21 joints, the paper's
// three joints repeated as modules (a roll joint about the last link's long axis, then the
// paper's two pitch joints), so that 12 DOF is the paper's robot itself (checked at start-up).
// On each, 64 random states and inputs drawn as bench/plant_fixture.hpp draws them (for the
// paper's robot, the very states of bench/dynamics_bench.cpp and bench/mujoco_bench.cpp: checked),
// cycled so that no result is cached:
//   - uvms: forward_dynamics and inverse_dynamics with full hydrodynamics, the same with added
//     mass, drag and buoyancy off (rigid bodies and gravity: Pinocchio's physics), and one
//     rk4_step (h = 1 ms, full hydrodynamics);
//   - MuJoCo 4: mj_forward and mj_step (RK4, h = 1 ms) on the model exported by uvms::to_mjcf,
//     its fluid model off and on, as bench/mujoco_bench.cpp does with MuJoCo 2.2.2;
//   - Pinocchio 4: aba (LOCAL and WORLD conventions) and rnea on the same tree built from the
//     uvms::Model (rigid bodies and gravity), once through the wheel's libpinocchio_default.so and
//     once from Pinocchio's headers compiled with uvms's flags (bench/pinocchio_tree.hpp).
// Before timing, the program checks that the engines compute the same thing (Pinocchio's aba and
// rnea against our rigid-body forward dynamics to 1e-10 relative, MuJoCo's qacc with its fluid
// model off to 1e-8) and that no timed call allocates (malloc counted), and aborts otherwise.
// A summary with the ratios and the growth with the DOF follows the table.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "pinocchio_tree.hpp"
#include "plant_fixture.hpp"
#include "uvms/dynamics/forward_dynamics.hpp"
#include "uvms/dynamics/inverse_dynamics.hpp"
#include "uvms/io/mjcf_export.hpp"
#include "uvms/io/model_io.hpp"
#include "uvms/simulation/integrator.hpp"

static_assert(mjVERSION_HEADER >= 4000000, "engines_bench needs MuJoCo 4's headers, not 2.2's");

// ---- allocation counter: malloc and its kin, for the whole process (Eigen, Pinocchio, MuJoCo
// and operator new all come here), counted only while `g_count_allocations` is set

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
}

namespace {
bool g_count_allocations = false;
long g_allocations = 0;
inline void count_allocation() {
  if (g_count_allocations) ++g_allocations;
}
}  // namespace

extern "C" {
void* malloc(size_t n) {
  count_allocation();
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t size) {
  count_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t n) {
  count_allocation();
  return __libc_realloc(p, n);
}
void* aligned_alloc(size_t alignment, size_t n) {
  count_allocation();
  return __libc_memalign(alignment, n);
}
void* memalign(size_t alignment, size_t n) {
  count_allocation();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** p, size_t alignment, size_t n) {
  count_allocation();
  *p = __libc_memalign(alignment, n);
  return *p ? 0 : 12;  // ENOMEM
}
}

namespace {

using uvms::Vec3;
using uvms::bench::kStates;
constexpr double kStep = 1e-3;  // s, the RK4 step of uvms and MuJoCo
constexpr int kDofs[] = {6, 12, 24, 48};

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "engines_bench: %s\n", what.c_str());
  std::exit(1);
}

// ---- the robots

// the paper's vehicle with two arms of (dof − 6) / 2 joints: the paper's joints 1-3 repeated,
// each repeat's first joint a roll about the last link's long axis (x) at its tip
uvms::Model arm_family(int dof) {
  const uvms::Model paper = uvms::default_model();
  const int k = (dof - 6) / 2;
  uvms::Model m = paper;
  if (k != 3) m.name = "paper_uvms_" + std::to_string(dof) + "dof";
  m.bodies.resize(1);
  m.joints.clear();
  m.arms.clear();
  for (int a = 0; a < paper.narms() && k > 0; ++a) {
    const uvms::Arm& from = paper.arms[a];
    const uvms::Body& last = paper.bodies[paper.joints[from.first_joint + 2].body];
    m.arms.push_back({from.name, m.njoints(), k});
    for (int i = 0; i < k; ++i) {
      uvms::Joint joint = paper.joints[from.first_joint + i % 3];
      uvms::Body body = paper.bodies[joint.body];
      if (i >= 3 && i % 3 == 0) {
        joint.origin_xyz = last.tip;
        joint.origin_R = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()).toRotationMatrix();
      }
      joint.name = from.name + "_" + std::to_string(i + 1);
      body.name = from.name + "_link_" + std::to_string(i + 1);
      body.parent = i == 0 ? 0 : m.nbodies() - 1;
      body.arm = a;
      joint.body = m.nbodies();
      m.bodies.push_back(body);
      m.joints.push_back(joint);
    }
  }
  m.reference_angles = Eigen::VectorXd::Zero(m.njoints());
  uvms::validate(m);
  return m;
}

// the same model with added mass, drag and buoyancy off: rigid bodies under gravity
uvms::Model rigid(uvms::Model m) {
  m.effects.added_mass = m.effects.drag = m.effects.buoyancy = false;
  return m;
}

// ---- MuJoCo 4

// MJCF text → mjModel through MuJoCo's virtual file system; fails with MuJoCo's message
mjModel* load_mjcf(const std::string& xml) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_addBufferVFS(&vfs, "model.xml", xml.data(), static_cast<int>(xml.size())) != 0)
    fail("MuJoCo: mj_addBufferVFS failed");
  char error[1024] = "";
  mjModel* m = mj_loadXML("model.xml", &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (!m || error[0] != '\0') fail(std::string("MuJoCo: ") + error);
  return m;
}

struct MujocoRobot {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::vector<Eigen::VectorXd> qpos, qvel, qfrc;  // per state

  MujocoRobot() = default;
  MujocoRobot(const MujocoRobot&) = delete;
  MujocoRobot& operator=(const MujocoRobot&) = delete;
  ~MujocoRobot() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }

  void set(size_t k) {
    std::copy_n(qpos[k].data(), m->nq, d->qpos);
    std::copy_n(qvel[k].data(), m->nv, d->qvel);
    std::copy_n(qfrc[k].data(), m->nv, d->qfrc_applied);
  }
};

// ---- one robot: its models, states and the engines' copies of it

struct Robot {
  int dof;
  uvms::Model model, model_rigid;
  uvms::Data data{model}, data_rigid{model_rigid};
  uvms::RkWorkspace work{model};
  std::vector<uvms::State> states;
  std::vector<Eigen::VectorXd> inputs;          // u
  std::vector<Eigen::VectorXd> zeta_dot_rigid;  // rigid forward dynamics of each state and input
  MujocoRobot mj[2];                            // fluid off, on
  std::unique_ptr<uvms::bench::PinocchioTree> pin[2];  // wheel library, headers with our flags

  explicit Robot(int dof_) : dof(dof_), model(arm_family(dof_)), model_rigid(rigid(model)) {
    // bench/plant_fixture.hpp's draw, expression for expression
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (int n = 0; n < kStates; ++n) {
      uvms::State s(model);
      s.r0 = 0.5 * Vec3(U(rng), U(rng), U(rng));
      s.q0 = Eigen::Quaterniond(1.0, 0.2 * U(rng), 0.2 * U(rng), 0.2 * U(rng)).normalized();
      for (int j = 0; j < model.njoints(); ++j) s.phi[j] = 3.0 * U(rng);
      for (int k = 0; k < model.nv(); ++k) s.zeta[k] = (k < 6 ? 0.2 : 1.0) * U(rng);
      states.push_back(s);
      Eigen::VectorXd u(model.nv());
      for (int k = 0; k < model.nv(); ++k) u[k] = (k < 6 ? 10.0 : 1.0) * U(rng);
      inputs.push_back(u);
    }
    for (int k = 0; k < kStates; ++k)
      zeta_dot_rigid.push_back(
          uvms::forward_dynamics(model_rigid, data_rigid, states[k], inputs[k]));
    setup_mujoco();
    setup_pinocchio();
  }

  // MuJoCo: qpos = [r_0; w, x, y, z; φ], qvel = [ṙ_0; R_0ᵀ ω_0; φ̇], qfrc the same rotation of u
  // (tests/mujoco/mujoco_crosscheck_test.cpp derives it)
  void setup_mujoco() {
    for (int fluid = 0; fluid < 2; ++fluid) {
      uvms::MjcfOptions options;
      options.fluid = fluid == 1;
      options.timestep = kStep;
      MujocoRobot& r = mj[fluid];
      r.m = load_mjcf(uvms::to_mjcf(model, options));
      r.d = mj_makeData(r.m);
      if (r.m->nq != model.nv() + 1 || r.m->nv != model.nv()) fail("MuJoCo: wrong nq or nv");
      for (int k = 0; k < kStates; ++k) {
        const uvms::State& s = states[k];
        const uvms::Mat3 R = s.q0.toRotationMatrix();
        Eigen::VectorXd qpos(r.m->nq), qvel = s.zeta, qfrc = inputs[k];
        qpos << s.r0, s.q0.w(), s.q0.x(), s.q0.y(), s.q0.z(), s.phi;
        qvel.segment<3>(3) = R.transpose() * s.zeta.segment<3>(3);
        qfrc.segment<3>(3) = R.transpose() * inputs[k].segment<3>(3);
        r.qpos.push_back(qpos);
        r.qvel.push_back(qvel);
        r.qfrc.push_back(qfrc);
      }
    }
  }

  // Pinocchio: the uvms tree in plain numbers; q = [r_0; x, y, z, w; φ], v = [R_0ᵀ ṙ_0; R_0ᵀ ω_0;
  // φ̇] (the base's twist in its frame, about its origin r_0), tau = [R_0ᵀ f_0; R_0ᵀ τ_0; τ_m];
  // a = v̇ = [R_0ᵀ r̈_0 − ω_b × v_b; R_0ᵀ ω̇_0; φ̈] (the frame turns with ω_b = R_0ᵀ ω_0)
  void setup_pinocchio() {
    uvms::bench::RigidTree tree;
    for (int i = 0; i < model.nbodies(); ++i) {
      const uvms::Body& b = model.bodies[i];
      uvms::bench::RigidBody rb;
      rb.parent = b.parent;
      rb.mass = b.mass;
      Eigen::Map<Vec3>(rb.com) = b.com;
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rb.inertia) = b.inertia;
      if (i > 0) {
        const uvms::Joint& joint = model.joints[i - 1];
        if (joint.body != i) fail("uvms model: joint j must move body j + 1");
        Eigen::Map<Vec3>(rb.origin_xyz) = joint.origin_xyz;
        Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rb.origin_R) = joint.origin_R;
        Eigen::Map<Vec3>(rb.axis) = joint.axis;
      }
      tree.bodies.push_back(rb);
    }
    if (model.effects.gravity) Eigen::Map<Vec3>(tree.gravity) = model.environment.gravity;
    pin[0].reset(uvms_pinocchio_wheel(tree));
    pin[1].reset(uvms_pinocchio_native(tree));

    std::vector<std::vector<double>> q, v, tau, a;
    for (int k = 0; k < kStates; ++k) {
      q.push_back(pin_q(states[k]));
      v.push_back(to_pin_force(states[k], states[k].zeta));  // the same rotation as a force
      tau.push_back(to_pin_force(states[k], inputs[k]));
      a.push_back(to_pin_acceleration(states[k], zeta_dot_rigid[k]));
    }
    for (auto& p : pin) {
      if (p->nq() != model.nv() + 1 || p->nv() != model.nv()) fail("Pinocchio: wrong nq or nv");
      p->set_states(q, v, tau, a);
    }
  }

  static std::vector<double> pin_q(const uvms::State& s) {
    std::vector<double> q = {s.r0.x(), s.r0.y(), s.r0.z(), s.q0.x(), s.q0.y(), s.q0.z(), s.q0.w()};
    q.insert(q.end(), s.phi.data(), s.phi.data() + s.phi.size());
    return q;
  }
  // [Rᵀ x_lin; Rᵀ x_ang; x_joints], for velocities and forces alike
  static std::vector<double> to_pin_force(const uvms::State& s, const Eigen::VectorXd& x) {
    const uvms::Mat3 R = s.q0.toRotationMatrix();
    Eigen::VectorXd y = x;
    y.head<3>() = R.transpose() * x.head<3>();
    y.segment<3>(3) = R.transpose() * x.segment<3>(3);
    return std::vector<double>(y.data(), y.data() + y.size());
  }
  static std::vector<double> to_pin_acceleration(const uvms::State& s,
                                                 const Eigen::VectorXd& zeta_dot) {
    const uvms::Mat3 R = s.q0.toRotationMatrix();
    const Vec3 v_b = R.transpose() * s.zeta.head<3>(), w_b = R.transpose() * s.zeta.segment<3>(3);
    Eigen::VectorXd a = zeta_dot;
    a.head<3>() = R.transpose() * zeta_dot.head<3>() - w_b.cross(v_b);
    a.segment<3>(3) = R.transpose() * zeta_dot.segment<3>(3);
    return std::vector<double>(a.data(), a.data() + a.size());
  }
};

std::map<int, std::unique_ptr<Robot>>& robots() {
  static std::map<int, std::unique_ptr<Robot>> r;
  return r;
}
Robot& robot(int dof) { return *robots().at(dof); }

double rel_err(const double* x, const std::vector<double>& ref) {
  double d = 0.0, n = 0.0;
  for (size_t i = 0; i < ref.size(); ++i) {
    d = std::max(d, std::abs(x[i] - ref[i]));
    n = std::max(n, std::abs(ref[i]));
  }
  return d / std::max(n, 1e-300);
}

// Pinocchio's aba and rnea against our rigid forward dynamics, MuJoCo's qacc (fluid off) too;
// the 12-DOF robot is the paper's and its states are the other benchmarks'
void cross_check(Robot& r) {
  const uvms::Model paper = uvms::default_model();
  if (r.dof == 12) {
    if (uvms::to_mjcf(r.model) != uvms::to_mjcf(paper)) fail("the 12-DOF robot is not paper_uvms");
    uvms::bench::PlantFixture plant;
    for (int k = 0; k < kStates; ++k)
      if (plant.states[k].r0 != r.states[k].r0 ||
          plant.states[k].q0.coeffs() != r.states[k].q0.coeffs() ||
          plant.states[k].phi != r.states[k].phi || plant.states[k].zeta != r.states[k].zeta ||
          plant.inputs[k] != r.inputs[k])
        fail("the states differ from bench/plant_fixture.hpp's");
  }
  // our own inverse dynamics gives u back
  double e_uvms = 0.0, e_aba[2][2] = {{0, 0}, {0, 0}}, e_rnea[2] = {0, 0}, e_mj = 0.0;
  for (int k = 0; k < kStates; ++k) {
    const Eigen::VectorXd& u =
        uvms::inverse_dynamics(r.model_rigid, r.data_rigid, r.states[k], r.zeta_dot_rigid[k]);
    e_uvms = std::max(e_uvms, rel_err(u.data(), std::vector<double>(r.inputs[k].data(),
                                                                    r.inputs[k].data() + r.dof)));
    const std::vector<double> a = Robot::to_pin_acceleration(r.states[k], r.zeta_dot_rigid[k]);
    const std::vector<double> tau = Robot::to_pin_force(r.states[k], r.inputs[k]);
    for (int p = 0; p < 2; ++p) {
      for (int world = 0; world < 2; ++world)
        e_aba[p][world] = std::max(e_aba[p][world], rel_err(r.pin[p]->aba(k, world), a));
      e_rnea[p] = std::max(e_rnea[p], rel_err(r.pin[p]->rnea(k), tau));
    }
    // MuJoCo's qacc = [r̈_0; R_0ᵀ ω̇_0; φ̈]
    MujocoRobot& m = r.mj[0];
    m.set(k);
    mj_forward(m.m, m.d);
    std::vector<double> qacc(r.zeta_dot_rigid[k].data(), r.zeta_dot_rigid[k].data() + r.dof);
    Eigen::Map<Vec3>(qacc.data() + 3) =
        r.states[k].q0.toRotationMatrix().transpose() * r.zeta_dot_rigid[k].segment<3>(3);
    e_mj = std::max(e_mj, rel_err(m.d->qacc, qacc));
  }
  std::printf(
      "cross-check, %2d DOF, largest relative error over %d states: uvms inverse dynamics %.1e; "
      "Pinocchio wheel aba %.1e / %.1e (LOCAL / WORLD), rnea %.1e; Pinocchio headers aba %.1e / "
      "%.1e, rnea %.1e; MuJoCo 4 qacc %.1e\n",
      r.dof, kStates, e_uvms, e_aba[0][0], e_aba[0][1], e_rnea[0], e_aba[1][0], e_aba[1][1],
      e_rnea[1], e_mj);
  const double worst =
      std::max({e_uvms, e_aba[0][0], e_aba[0][1], e_aba[1][0], e_aba[1][1], e_rnea[0], e_rnea[1]});
  if (!(worst <= 1e-10)) fail("Pinocchio or uvms disagree beyond 1e-10 relative");
  if (!(e_mj <= 1e-8)) fail("MuJoCo 4 disagrees beyond 1e-8 relative");
}

// ---- the timed calls, one function per engine and call; each is run once to warm up and then
// under the allocation counter before any timing (allocation_check)

void uvms_forward(Robot& r, size_t k) {
  benchmark::DoNotOptimize(
      uvms::forward_dynamics(r.model, r.data, r.states[k], r.inputs[k]).data());
}
void uvms_forward_rigid(Robot& r, size_t k) {
  benchmark::DoNotOptimize(
      uvms::forward_dynamics(r.model_rigid, r.data_rigid, r.states[k], r.inputs[k]).data());
}
void uvms_inverse(Robot& r, size_t k) {
  benchmark::DoNotOptimize(
      uvms::inverse_dynamics(r.model, r.data, r.states[k], r.zeta_dot_rigid[k]).data());
}
void uvms_inverse_rigid(Robot& r, size_t k) {
  benchmark::DoNotOptimize(
      uvms::inverse_dynamics(r.model_rigid, r.data_rigid, r.states[k], r.zeta_dot_rigid[k]).data());
}

// the step starts from a stored state, copied into storage of its size (no allocation)
struct Rk4 {
  uvms::State s;
  void operator()(Robot& r, size_t k) {
    s = r.states[k];
    uvms::rk4_step(r.model, r.data, r.work, s, r.inputs[k], kStep);
    benchmark::DoNotOptimize(s.zeta.data());
  }
};

void mujoco_forward(Robot& r, int fluid, size_t k) {
  MujocoRobot& m = r.mj[fluid];
  m.set(k);
  mj_forward(m.m, m.d);
  benchmark::DoNotOptimize(m.d->qacc);
}
void mujoco_step(Robot& r, int fluid, size_t k) {
  MujocoRobot& m = r.mj[fluid];
  m.set(k);
  mj_step(m.m, m.d);
  benchmark::DoNotOptimize(m.d->qpos);
}

// the counter counts malloc's and operator new's callers anywhere in the process
void allocation_counter_self_test() {
  g_allocations = 0;
  g_count_allocations = true;
  void* p = std::malloc(16);
  benchmark::DoNotOptimize(p);
  std::free(p);
  auto* v = new std::vector<double>(8);
  benchmark::DoNotOptimize(v);
  delete v;
  g_count_allocations = false;
  if (g_allocations < 2) fail("the allocation counter does not see malloc or operator new");
}

void allocation_check(Robot& r) {
  Rk4 rk4{r.states[0]};
  auto each = [&](auto&& call) {
    call(0);  // warm-up: lazily sized buffers, if any
    g_allocations = 0;
    g_count_allocations = true;
    for (int k = 0; k < kStates; ++k) call(k);
    g_count_allocations = false;
    return g_allocations;
  };
  long n = 0;
  n += each([&](size_t k) { uvms_forward(r, k); });
  n += each([&](size_t k) { uvms_forward_rigid(r, k); });
  n += each([&](size_t k) { uvms_inverse(r, k); });
  n += each([&](size_t k) { uvms_inverse_rigid(r, k); });
  n += each([&](size_t k) { rk4(r, k); });
  for (int fluid = 0; fluid < 2; ++fluid) {
    n += each([&](size_t k) { mujoco_forward(r, fluid, k); });
    n += each([&](size_t k) { mujoco_step(r, fluid, k); });
  }
  for (int p = 0; p < 2; ++p) {
    n += each([&](size_t k) { benchmark::DoNotOptimize(r.pin[p]->aba(int(k), false)); });
    n += each([&](size_t k) { benchmark::DoNotOptimize(r.pin[p]->aba(int(k), true)); });
    n += each([&](size_t k) { benchmark::DoNotOptimize(r.pin[p]->rnea(int(k))); });
  }
  if (n != 0)
    fail(std::to_string(n) + " allocations in the timed calls, " + std::to_string(r.dof) + " DOF");
}

// ---- benchmarks: range(0) is the DOF; MuJoCo's range(1) its fluid model (0 off, 1 on);
// Pinocchio's aba range(1) the convention (0 LOCAL, 1 WORLD)

template <typename Call>
void run(benchmark::State& st, Call&& call) {
  size_t n = 0;
  for (auto _ : st) {
    call(n++ % kStates);
    benchmark::ClobberMemory();
  }
}

void BM_Uvms_ForwardDynamics(benchmark::State& st) {
  Robot& r = robot(st.range(0));
  run(st, [&](size_t k) { uvms_forward(r, k); });
}
void BM_Uvms_ForwardDynamicsRigid(benchmark::State& st) {
  Robot& r = robot(st.range(0));
  run(st, [&](size_t k) { uvms_forward_rigid(r, k); });
}
void BM_Uvms_InverseDynamics(benchmark::State& st) {
  Robot& r = robot(st.range(0));
  run(st, [&](size_t k) { uvms_inverse(r, k); });
}
void BM_Uvms_InverseDynamicsRigid(benchmark::State& st) {
  Robot& r = robot(st.range(0));
  run(st, [&](size_t k) { uvms_inverse_rigid(r, k); });
}
void BM_Uvms_Rk4Step(benchmark::State& st) {
  Robot& r = robot(st.range(0));
  Rk4 rk4{r.states[0]};
  run(st, [&](size_t k) { rk4(r, k); });
}
void BM_Mujoco4_Forward(benchmark::State& st) {
  Robot& r = robot(st.range(0));
  const int fluid = st.range(1);
  run(st, [&](size_t k) { mujoco_forward(r, fluid, k); });
}
void BM_Mujoco4_StepRk4(benchmark::State& st) {
  Robot& r = robot(st.range(0));
  const int fluid = st.range(1);
  run(st, [&](size_t k) { mujoco_step(r, fluid, k); });
}
void BM_Pinocchio4_Aba(benchmark::State& st) {
  uvms::bench::PinocchioTree& p = *robot(st.range(0)).pin[0];
  const bool world = st.range(1) == 1;
  run(st, [&](size_t k) { benchmark::DoNotOptimize(p.aba(int(k), world)); });
}
void BM_Pinocchio4_Rnea(benchmark::State& st) {
  uvms::bench::PinocchioTree& p = *robot(st.range(0)).pin[0];
  run(st, [&](size_t k) { benchmark::DoNotOptimize(p.rnea(int(k))); });
}
void BM_Pinocchio4Native_Aba(benchmark::State& st) {
  uvms::bench::PinocchioTree& p = *robot(st.range(0)).pin[1];
  const bool world = st.range(1) == 1;
  run(st, [&](size_t k) { benchmark::DoNotOptimize(p.aba(int(k), world)); });
}
void BM_Pinocchio4Native_Rnea(benchmark::State& st) {
  uvms::bench::PinocchioTree& p = *robot(st.range(0)).pin[1];
  run(st, [&](size_t k) { benchmark::DoNotOptimize(p.rnea(int(k))); });
}

void dofs(benchmark::internal::Benchmark* b) {
  b->ArgName("dof");
  for (int d : kDofs) b->Arg(d);
}
void dofs_and(benchmark::internal::Benchmark* b, const char* name) {
  b->ArgNames({"dof", name});
  for (int d : kDofs)
    for (int x = 0; x < 2; ++x) b->Args({d, x});
}
void dofs_fluid(benchmark::internal::Benchmark* b) { dofs_and(b, "fluid"); }
void dofs_world(benchmark::internal::Benchmark* b) { dofs_and(b, "world"); }

BENCHMARK(BM_Uvms_ForwardDynamics)->Apply(dofs);
BENCHMARK(BM_Uvms_ForwardDynamicsRigid)->Apply(dofs);
BENCHMARK(BM_Uvms_InverseDynamics)->Apply(dofs);
BENCHMARK(BM_Uvms_InverseDynamicsRigid)->Apply(dofs);
BENCHMARK(BM_Uvms_Rk4Step)->Apply(dofs);
BENCHMARK(BM_Mujoco4_Forward)->Apply(dofs_fluid);
BENCHMARK(BM_Mujoco4_StepRk4)->Apply(dofs_fluid);
BENCHMARK(BM_Pinocchio4_Aba)->Apply(dofs_world);
BENCHMARK(BM_Pinocchio4_Rnea)->Apply(dofs);
BENCHMARK(BM_Pinocchio4Native_Aba)->Apply(dofs_world);
BENCHMARK(BM_Pinocchio4Native_Rnea)->Apply(dofs);

// ---- the console table, then per DOF the times (medians) and the ratios to ours

class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  SummaryReporter() : ConsoleReporter(isatty(fileno(stdout)) ? OO_ColorTabular : OO_Tabular) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (run.run_type != Run::RT_Iteration && !median) continue;
      const std::string name = run.run_name.str();
      if (median || !ns_.count(name)) ns_[name] = run.GetAdjustedCPUTime() * unit_ns(run.time_unit);
    }
  }

  void Summary() const {
    std::printf(
        "\nsummary: CPU time per call in us, median of the repetitions; ratio = theirs / ours "
        "(> 1: uvms is faster)\n");
    std::printf(
        "%4s | %8s %8s %8s %8s %8s | %8s %8s %8s %8s | %8s %8s %8s | %8s %8s %8s | %7s %7s %7s "
        "%7s\n",
        "DOF", "fd", "fdrigid", "id", "idrigid", "rk4", "mjfwd0", "mjfwd1", "mjstep0", "mjstep1",
        "aba", "abaW", "rnea", "nat.aba", "nat.abaW", "nat.rnea", "step1/", "aba/", "natAba/",
        "rnea/");
    for (int d : kDofs) {
      const std::string s = "/dof:" + std::to_string(d);
      const double fd = get("BM_Uvms_ForwardDynamics" + s), step = get("BM_Uvms_Rk4Step" + s),
                   id = get("BM_Uvms_InverseDynamics" + s);
      const double aba = best(get("BM_Pinocchio4_Aba" + s + "/world:0"),
                              get("BM_Pinocchio4_Aba" + s + "/world:1"));
      const double naba = best(get("BM_Pinocchio4Native_Aba" + s + "/world:0"),
                               get("BM_Pinocchio4Native_Aba" + s + "/world:1"));
      std::printf(
          "%4d | %8.3f %8.3f %8.3f %8.3f %8.3f | %8.3f %8.3f %8.3f %8.3f | %8.3f %8.3f %8.3f | "
          "%8.3f %8.3f %8.3f | %7.2f %7.2f %7.2f %7.2f\n",
          d, us(fd), us(get("BM_Uvms_ForwardDynamicsRigid" + s)), us(id),
          us(get("BM_Uvms_InverseDynamicsRigid" + s)), us(step),
          us(get("BM_Mujoco4_Forward" + s + "/fluid:0")),
          us(get("BM_Mujoco4_Forward" + s + "/fluid:1")),
          us(get("BM_Mujoco4_StepRk4" + s + "/fluid:0")),
          us(get("BM_Mujoco4_StepRk4" + s + "/fluid:1")),
          us(get("BM_Pinocchio4_Aba" + s + "/world:0")),
          us(get("BM_Pinocchio4_Aba" + s + "/world:1")), us(get("BM_Pinocchio4_Rnea" + s)),
          us(get("BM_Pinocchio4Native_Aba" + s + "/world:0")),
          us(get("BM_Pinocchio4Native_Aba" + s + "/world:1")),
          us(get("BM_Pinocchio4Native_Rnea" + s)),
          ratio(get("BM_Mujoco4_StepRk4" + s + "/fluid:1"), step), ratio(aba, fd), ratio(naba, fd),
          ratio(get("BM_Pinocchio4_Rnea" + s), id));
    }
    std::printf(
        "  fd, id: uvms forward / inverse dynamics, full hydrodynamics; rigid: added mass, drag, "
        "buoyancy off; rk4: uvms RK4 step, h = 1 ms\n"
        "  mjfwd, mjstep: MuJoCo 4 mj_forward, mj_step (RK4, h = 1 ms), fluid model off (0) / on "
        "(1)\n"
        "  aba (LOCAL), abaW (WORLD), rnea: Pinocchio 4, the wheel's library; nat.: its headers "
        "compiled with our flags\n"
        "  step1/ = mjstep1 / rk4 (target >= 5); aba/ = min(aba, abaW) / fd and natAba/ the same "
        "with nat. (target >= 1); rnea/ = rnea / id\n");

    // growth with the DOF
    std::printf(
        "\ngrowth with the DOF n: t6 = the vehicle alone (us); b = us per added DOF, the slope of "
        "a least-squares line\nthrough 12, 24, 48 DOF, and its largest relative residual; the "
        "ratios of 48 DOF's time to 12's and to 6's\n");
    std::printf("  %-34s %8s %8s %9s %8s %8s\n", "", "t6", "b", "residual", "t48/t12", "t48/t6");
    growth("uvms forward dynamics, full", "BM_Uvms_ForwardDynamics", "");
    growth("uvms forward dynamics, rigid", "BM_Uvms_ForwardDynamicsRigid", "");
    growth("uvms inverse dynamics, full", "BM_Uvms_InverseDynamics", "");
    growth("uvms RK4 step, full", "BM_Uvms_Rk4Step", "");
    growth("MuJoCo 4 mj_forward, fluid off", "BM_Mujoco4_Forward", "/fluid:0");
    growth("MuJoCo 4 mj_step RK4, fluid on", "BM_Mujoco4_StepRk4", "/fluid:1");
    growth("Pinocchio 4 aba LOCAL (wheel)", "BM_Pinocchio4_Aba", "/world:0");
    growth("Pinocchio 4 aba WORLD (wheel)", "BM_Pinocchio4_Aba", "/world:1");
    growth("Pinocchio 4 rnea (wheel)", "BM_Pinocchio4_Rnea", "");
    growth("Pinocchio 4 aba LOCAL (headers)", "BM_Pinocchio4Native_Aba", "/world:0");
    growth("Pinocchio 4 aba WORLD (headers)", "BM_Pinocchio4Native_Aba", "/world:1");
    growth("Pinocchio 4 rnea (headers)", "BM_Pinocchio4Native_Rnea", "");
  }

 private:
  double get(const std::string& name) const {
    const auto it = ns_.find(name);
    return it == ns_.end() ? -1.0 : it->second;
  }
  static double us(double ns) { return ns < 0.0 ? NAN : ns * 1e-3; }
  static double ratio(double theirs, double ours) {
    return theirs < 0.0 || ours < 0.0 ? NAN : theirs / ours;
  }
  static double best(double a, double b) {
    if (a < 0.0) return b;
    if (b < 0.0) return a;
    return std::min(a, b);
  }
  // a least-squares line t = a + b n through the robots with arms (12, 24, 48 DOF: 7, 19 and 43
  // bodies), its largest relative residual, and the ratios to the vehicle alone and to 12 DOF
  void growth(const char* label, const std::string& name, const std::string& suffix) const {
    auto t = [&](int d) { return get(name + "/dof:" + std::to_string(d) + suffix) * 1e-3; };
    for (int d : kDofs)
      if (t(d) < 0.0) return;
    const int n[] = {12, 24, 48};
    double sn = 0, st = 0, snn = 0, snt = 0;
    for (int d : n) {
      sn += d;
      st += t(d);
      snn += double(d) * d;
      snt += d * t(d);
    }
    const double b = (3 * snt - sn * st) / (3 * snn - sn * sn), a = (st - b * sn) / 3;
    double residual = 0.0;
    for (int d : n) residual = std::max(residual, std::abs(a + b * d - t(d)) / t(d));
    std::printf("  %-34s %8.3f %8.4f %7.1f %% %8.2f %8.2f\n", label, t(6), b, 100 * residual,
                t(48) / t(12), t(48) / t(6));
  }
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
  std::map<std::string, double> ns_;
};

}  // namespace

int main(int argc, char** argv) {
  uvms::bench::add_context();
  benchmark::AddCustomContext("mujoco", mj_versionString());
  benchmark::AddCustomContext("uvms flags", UVMS_ENGINES_FLAGS);
  for (int d : kDofs) robots()[d] = std::make_unique<Robot>(d);
  benchmark::AddCustomContext("pinocchio (wheel)", robot(12).pin[0]->describe());
  benchmark::AddCustomContext("pinocchio (headers)", robot(12).pin[1]->describe());
  if (mj_version() != mjVERSION_HEADER) fail("MuJoCo's library and headers differ in version");
  allocation_counter_self_test();
  for (int d : kDofs) {
    cross_check(robot(d));
    allocation_check(robot(d));
  }
  std::printf("no allocation in any timed call\n\n");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.Summary();
  benchmark::Shutdown();
  robots().clear();
  return 0;
}
