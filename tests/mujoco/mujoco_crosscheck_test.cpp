// The rigid-body dynamics against an independent engine (design §9): every test model, exported
// with to_mjcf() and loaded by MuJoCo, with added mass, drag and buoyancy off, with and without
// gravity. Our mass matrix, bias N ζ + f_D and forward dynamics ζ̇ must match MuJoCo's
// mj_fullM(qM), qfrc_bias and qacc (mj_forward with qfrc_applied) to 1e-8 relative, after the
// change of velocity coordinates derived below. The exported file must load and step without a
// warning, and its kinematics (body frames, centres of mass, sites) must be ours.
//
// Coordinates. Ours: ζ = [ṙ_0; ω_0; φ̇] with ṙ_0 (CoM velocity) and ω_0 in Σ_I (design §1).
// MuJoCo's free joint: qpos = [r_0; quaternion w x y z; φ], qvel = [v; ω_b; φ̇] with v the velocity
// of the body frame's origin in the world frame and ω_b the angular velocity in the body frame.
// Σ_0's origin is the vehicle's CoM, so v = ṙ_0 (the same point), and ω_0 = R_0 ω_b. So
//   ζ = T qvel,   T = blockdiag(E₃, R_0, P),
// P taking MuJoCo's dof order to ours (read from the joint names). T is orthogonal: T⁻¹ = Tᵀ.
//   Accelerations: ζ̇ = T q̈ + Ṫ qvel. Ṫ's one non-zero block is Ṙ_0 = ω̃_0 R_0 (ω_0 in Σ_I), and
//   Ṙ_0 ω_b = ω_0 × (R_0 ω_b) = ω_0 × ω_0 = 0, so ζ̇ = T qacc exactly (ω̇_0 = R_0 ω̇_b).
//   Forces: the power is the same in both coordinates, uᵀ ζ = u_mjᵀ qvel for every velocity, so
//   u_mj = Tᵀ u: MuJoCo's free-joint force is f_0 in Σ_I and its torque τ_b = R_0ᵀ τ_0, both about
//   the body origin, which is r_0, the point our τ_0 is taken about.
//   Mass matrix: the kinetic energy is the same, ½ qvelᵀ M_mj qvel = ½ ζᵀ M ζ, so
//   M = T⁻ᵀ M_mj T⁻¹ = T M_mj Tᵀ.
//   Bias: MuJoCo solves M_mj qacc + c_mj = u_mj (c_mj = qfrc_bias: Coriolis, centrifugal and
//   gravity forces). With qacc = Tᵀ ζ̇ and u_mj = Tᵀ u, multiplying by T gives
//   T M_mj Tᵀ ζ̇ + T c_mj = u, so N ζ + f_D = T c_mj, with no Ṫ term since Ṫ qvel = 0.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "test_models.hpp"
#include "test_util.hpp"
#include "uvms/dynamics/forward_dynamics.hpp"
#include "uvms/io/mjcf_export.hpp"
#include "uvms/io/model_io.hpp"
#include "uvms/kinematics/kinematics.hpp"
#include "uvms/model/data.hpp"

namespace uvms {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr int kStates = 100;
constexpr double kTolerance = 1e-8;  // relative

// every warning MuJoCo raises while the tests run (loading, stepping)
std::vector<std::string>& mujoco_warnings() {
  static std::vector<std::string> warnings;
  return warnings;
}
void record_warning(const char* msg) { mujoco_warnings().emplace_back(msg); }

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// MJCF text → mjModel through MuJoCo's virtual file system; `error` gets MuJoCo's error or
// warning message (empty if none)
std::unique_ptr<mjModel, MjModelDeleter> load_mjcf(const std::string& xml, std::string& error) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) return nullptr;
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char buf[1024] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), buf, sizeof buf);
  mj_deleteVFS(vfs.get());
  error = buf;
  return std::unique_ptr<mjModel, MjModelDeleter>(m);
}

// a model, its MuJoCo twin and the map between their coordinates
class Twin {
 public:
  explicit Twin(const Model& model, const MjcfOptions& options = {}) : model_(model), data_(model) {
    mju_user_warning = record_warning;
    const std::string xml = to_mjcf(model_, options);
    m_ = load_mjcf(xml, load_message_);
    if (!m_) return;
    d_.reset(mj_makeData(m_.get()));
    // MuJoCo's ids and addresses of our bodies and joints
    for (const Body& b : model_.bodies)
      body_id_.push_back(mj_name2id(m_.get(), mjOBJ_BODY, b.name.c_str()));
    for (const Joint& j : model_.joints) {
      const int id = mj_name2id(m_.get(), mjOBJ_JOINT, j.name.c_str());
      qpos_adr_.push_back(id < 0 ? -1 : m_->jnt_qposadr[id]);
      dof_adr_.push_back(id < 0 ? -1 : m_->jnt_dofadr[id]);
    }
  }

  bool loaded() const { return m_ && d_; }
  const std::string& load_message() const { return load_message_; }
  const mjModel& m() const { return *m_; }
  mjData& d() { return *d_; }
  Data& data() { return data_; }
  int body_id(int body) const { return body_id_[body]; }
  int dof_adr(int joint) const { return dof_adr_[joint]; }

  // qpos, qvel from our state (qvel = Tᵀ ζ)
  void set_state(const State& s) {
    for (int i = 0; i < 3; ++i) d_->qpos[i] = s.r0[i];
    d_->qpos[3] = s.q0.w();
    d_->qpos[4] = s.q0.x();
    d_->qpos[5] = s.q0.y();
    d_->qpos[6] = s.q0.z();
    for (int j = 0; j < model_.njoints(); ++j) d_->qpos[qpos_adr_[j]] = s.phi[j];
    Eigen::Map<Eigen::VectorXd>(d_->qvel, m_->nv) = T(s).transpose() * s.zeta;
  }

  // ζ = T qvel (see the file's comment)
  Eigen::MatrixXd T(const State& s) const {
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(model_.nv(), m_->nv);
    T.block<3, 3>(0, 0).setIdentity();
    T.block<3, 3>(3, 3) = s.q0.toRotationMatrix();
    for (int j = 0; j < model_.njoints(); ++j) T(6 + j, dof_adr_[j]) = 1.0;
    return T;
  }

  Eigen::MatrixXd full_M() const {
    RowMatrix M(m_->nv, m_->nv);
    mj_fullM(m_.get(), M.data(), d_->qM);
    return M;
  }

  int warnings() const {
    int n = 0;
    for (int i = 0; i < mjNWARNING; ++i) n += d_->warning[i].number;
    return n;
  }

 private:
  Model model_;
  Data data_;
  std::unique_ptr<mjModel, MjModelDeleter> m_;
  std::unique_ptr<mjData, MjDataDeleter> d_;
  std::string load_message_;
  std::vector<int> body_id_, qpos_adr_, dof_adr_;
};

// the test models with added mass, drag and buoyancy off, gravity as asked
Model rigid_model(const std::string& name, bool gravity) {
  Model model = test::load_test_model(name);
  model.effects.added_mass = false;
  model.effects.drag = false;
  model.effects.buoyancy = false;
  model.effects.gravity = gravity;
  return model;
}

class MujocoExport : public ::testing::TestWithParam<std::string> {};

// the file loads with no error or warning, in both fluid settings, and steps from random states
// without raising any of mjData's warnings
TEST_P(MujocoExport, LoadsAndStepsWithoutWarnings) {
  for (const bool fluid : {false, true}) {
    SCOPED_TRACE(fluid ? "fluid on" : "fluid off");
    const Model model = test::load_test_model(GetParam());
    MjcfOptions options;
    options.fluid = fluid;
    mujoco_warnings().clear();
    Twin twin(model, options);
    ASSERT_TRUE(twin.loaded()) << twin.load_message();
    EXPECT_EQ(twin.load_message(), "");
    EXPECT_EQ(twin.m().nbody, model.nbodies() + 1);
    EXPECT_EQ(twin.m().nv, model.nv());
    EXPECT_EQ(twin.m().nsite, static_cast<int>(model.thrusters.size()) + model.narms());
    EXPECT_EQ(twin.m().opt.integrator, mjINT_RK4);
    EXPECT_EQ(twin.m().opt.timestep, 1e-3);
    std::mt19937 rng(40);
    for (int n = 0; n < 5; ++n) {
      twin.set_state(test::random_state(model, rng));
      for (int k = 0; k < 20; ++k) mj_step(&twin.m(), &twin.d());
    }
    EXPECT_EQ(twin.warnings(), 0);
    EXPECT_TRUE(mujoco_warnings().empty()) << mujoco_warnings().front();
  }
}

// MuJoCo's body frames, centres of mass, masses and sites are ours: the tree, the joint frames
// and axes, the inertial frames and the site placement were exported right
TEST_P(MujocoExport, KinematicsAndMassesMatch) {
  const Model model = test::load_test_model(GetParam());
  Twin twin(model);
  ASSERT_TRUE(twin.loaded()) << twin.load_message();
  const mjModel& m = twin.m();
  mjData& d = twin.d();
  for (int i = 0; i < model.nbodies(); ++i) {
    ASSERT_GE(twin.body_id(i), 0) << model.bodies[i].name;
    EXPECT_EQ(m.body_mass[twin.body_id(i)], model.bodies[i].mass);
  }
  std::mt19937 rng(41);
  for (int n = 0; n < 20; ++n) {
    const State s = test::random_state(model, rng);
    twin.set_state(s);
    mj_forward(&m, &d);
    forward_kinematics(model, twin.data(), s);
    const Data& data = twin.data();
    for (int i = 0; i < model.nbodies(); ++i) {
      const int id = twin.body_id(i);
      const BodyData& bd = data.bodies[i];
      EXPECT_LT((Eigen::Map<const Vec3>(d.xpos + 3 * id) - bd.p).norm(), 1e-12);
      EXPECT_LT((Eigen::Map<const Vec3>(d.xipos + 3 * id) - bd.r).norm(), 1e-12);
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d.xmat + 9 * id);
      EXPECT_LT((R - bd.R).norm(), 1e-12) << model.bodies[i].name;
    }
    const Mat3& R0 = data.bodies[0].R;
    for (const Thruster& t : model.thrusters) {
      const int id = mj_name2id(&m, mjOBJ_SITE, ("thruster_" + t.name).c_str());
      ASSERT_GE(id, 0) << t.name;
      EXPECT_LT((Eigen::Map<const Vec3>(d.site_xpos + 3 * id) - (s.r0 + R0 * t.position)).norm(),
                1e-12);
      const Vec3 z(d.site_xmat[9 * id + 2], d.site_xmat[9 * id + 5], d.site_xmat[9 * id + 8]);
      EXPECT_LT((z - R0 * t.direction).norm(), 1e-12) << t.name;
    }
    for (int a = 0; a < model.narms(); ++a) {
      const int id = mj_name2id(&m, mjOBJ_SITE, ("tip_" + model.arms[a].name).c_str());
      ASSERT_GE(id, 0) << model.arms[a].name;
      EXPECT_LT((Eigen::Map<const Vec3>(d.site_xpos + 3 * id) - data.tip_position[a]).norm(),
                1e-12);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, MujocoExport, ::testing::ValuesIn(test::test_model_names()));

// MuJoCo's tree, masses and body frames are ours (through the same check as above)
void expect_same_tree_and_frames(const Model& model, Twin& twin, std::mt19937& rng) {
  const mjModel& m = twin.m();
  for (int i = 0; i < model.nbodies(); ++i) {
    ASSERT_GE(twin.body_id(i), 0) << "body " << i;
    const int parent = model.bodies[i].parent;
    EXPECT_EQ(m.body_parentid[twin.body_id(i)], parent < 0 ? 0 : twin.body_id(parent));
    EXPECT_EQ(m.body_mass[twin.body_id(i)], model.bodies[i].mass);
  }
  for (int j = 0; j < model.njoints(); ++j) ASSERT_GE(twin.dof_adr(j), 0) << "joint " << j;
  const State s = test::random_state(model, rng);
  twin.set_state(s);
  mj_forward(&m, &twin.d());
  forward_kinematics(model, twin.data(), s);
  double max_error = 0.0;
  for (int i = 0; i < model.nbodies(); ++i) {
    const Eigen::Map<const Vec3> p(twin.d().xpos + 3 * twin.body_id(i));
    max_error = std::max(max_error, (p - twin.data().bodies[i].p).norm());
  }
  // rounding grows along a chain: 1e-10 m over 10 m
  EXPECT_LT(max_error, 1e-10);
}

// an arm of n joints nests n bodies: at the longest MuJoCo 2.2 reads (its XML parser, tinyxml2
// before 10.0, refuses elements nested deeper than 100; tests/io/mjcf_export_test.cpp checks a
// 2000-joint chain with libxml2), MuJoCo loads the document without a warning, and its tree,
// masses and body frames are ours
TEST(MujocoLongChain, LoadsAndMatches) {
  const Model model = parse_model(test::chain_model_yaml(95), "chain.yaml");
  mujoco_warnings().clear();
  Twin twin(model);
  ASSERT_TRUE(twin.loaded()) << twin.load_message();
  EXPECT_EQ(twin.load_message(), "");
  EXPECT_EQ(twin.m().nbody, model.nbodies() + 1);
  EXPECT_EQ(twin.m().nv, model.nv());
  std::mt19937 rng(43);
  expect_same_tree_and_frames(model, twin, rng);
  EXPECT_TRUE(mujoco_warnings().empty()) << mujoco_warnings().front();
}

// names with XML's markup characters, comment delimiters and text beyond ASCII reach MuJoCo
// intact: it finds every body, joint and site by the model's own names
TEST(MujocoNames, HostileNamesAreFoundByName) {
  Model model = default_model();
  model.name = "x -- y --> <!-- z -";
  model.bodies[0].name = "<vehicle & \"co\">";
  model.bodies[1].name = "it's --> ]]> <!-- -";
  model.bodies[2].name = "&amp; &#38; &lt;";
  model.joints[0].name = "'\"'\"";
  model.joints[1].name = "--";
  model.joints[2].name = "m\xc3\xa9ga \xf0\x9f\xa4\x96";
  model.thrusters[0].name = "a>b";
  model.arms[0].name = "bras<droit>";
  model.arms[1].name = "-->";
  Twin twin(model);
  ASSERT_TRUE(twin.loaded()) << twin.load_message();
  std::mt19937 rng(44);
  expect_same_tree_and_frames(model, twin, rng);
  for (const Thruster& t : model.thrusters) {
    EXPECT_GE(mj_name2id(&twin.m(), mjOBJ_SITE, ("thruster_" + t.name).c_str()), 0) << t.name;
  }
  for (const Arm& a : model.arms) {
    EXPECT_GE(mj_name2id(&twin.m(), mjOBJ_SITE, ("tip_" + a.name).c_str()), 0) << a.name;
  }
}

struct DynamicsCase {
  std::string model;
  bool gravity;
};
void PrintTo(const DynamicsCase& c, std::ostream* os) {
  *os << c.model << (c.gravity ? ", gravity on" : ", gravity off");
}

class MujocoDynamics : public ::testing::TestWithParam<DynamicsCase> {};

// M, N ζ + f_D and ζ̇ against MuJoCo's qM, qfrc_bias and qacc at random states and inputs
TEST_P(MujocoDynamics, RigidBodyDynamicsMatch) {
  const Model model = rigid_model(GetParam().model, GetParam().gravity);
  Twin twin(model);
  ASSERT_TRUE(twin.loaded()) << twin.load_message();
  const mjModel& m = twin.m();
  mjData& d = twin.d();
  Data& data = twin.data();
  std::mt19937 rng(42);
  double max_M = 0.0, max_bias = 0.0, max_zeta_dot = 0.0;
  for (int n = 0; n < kStates; ++n) {
    const State s = test::random_state(model, rng);
    forward_dynamics_crba(model, data, s, Eigen::VectorXd::Zero(model.nv()));
    const Eigen::VectorXd u = test::random_input(model, rng, data.M);
    // ζ̇ by articulated bodies, then M, the bias and ζ̇ again through M
    const Eigen::VectorXd zeta_dot_aba = forward_dynamics(model, data, s, u);
    forward_dynamics_crba(model, data, s, u);

    // MuJoCo at the same state with the same generalized force, u_mj = Tᵀ u
    const Eigen::MatrixXd T = twin.T(s);
    twin.set_state(s);
    Eigen::Map<Eigen::VectorXd>(d.qfrc_applied, m.nv) = T.transpose() * u;
    mj_forward(&m, &d);

    const Eigen::MatrixXd M_mj = T * twin.full_M() * T.transpose();
    const Eigen::VectorXd bias_mj = T * Eigen::Map<const Eigen::VectorXd>(d.qfrc_bias, m.nv);
    const Eigen::VectorXd zeta_dot_mj = T * Eigen::Map<const Eigen::VectorXd>(d.qacc, m.nv);
    const double e_M = test::relative_error(data.M, M_mj);
    const double e_bias = test::relative_error(data.bias, bias_mj);
    const double e_zeta_dot = std::max(test::relative_error(data.zeta_dot, zeta_dot_mj),
                                       test::relative_error(zeta_dot_aba, zeta_dot_mj));
    EXPECT_LT(e_M, kTolerance) << "state " << n;
    EXPECT_LT(e_bias, kTolerance) << "state " << n;
    EXPECT_LT(e_zeta_dot, kTolerance) << "state " << n;
    max_M = std::max(max_M, e_M);
    max_bias = std::max(max_bias, e_bias);
    max_zeta_dot = std::max(max_zeta_dot, e_zeta_dot);
  }
  EXPECT_EQ(twin.warnings(), 0);
  RecordProperty("max_rel_err_M", std::to_string(max_M));
  RecordProperty("max_rel_err_bias", std::to_string(max_bias));
  RecordProperty("max_rel_err_zeta_dot", std::to_string(max_zeta_dot));
  std::printf("[ max rel ] %s, gravity %s: M %.2e, bias %.2e, zeta_dot %.2e (%d states)\n",
              GetParam().model.c_str(), GetParam().gravity ? "on" : "off", max_M, max_bias,
              max_zeta_dot, kStates);
}

std::vector<DynamicsCase> dynamics_cases() {
  std::vector<DynamicsCase> cases;
  for (const std::string& name : test::test_model_names()) {
    cases.push_back({name, false});
    cases.push_back({name, true});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Models, MujocoDynamics, ::testing::ValuesIn(dynamics_cases()),
                         [](const ::testing::TestParamInfo<DynamicsCase>& info) {
                           return info.param.model +
                                  (info.param.gravity ? "_gravity" : "_no_gravity");
                         });

}  // namespace
}  // namespace uvms
