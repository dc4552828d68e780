// The uvms command-line tool (design §8), run as a program: `model check` reports the default
// robot's physics, `dynamics` prints an M, bias and ζ̇ that satisfy eq. 13 and the momentum and
// energy identities, and bad input of every kind gives a message naming the file and the key
// and a non-zero exit.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "app/app_files.hpp"
#include "test_models.hpp"
#include "test_util.hpp"

namespace uvms {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kExitBadInput = 2;
constexpr int kNumJoints = 6;  // the default robot: two 3-joint arms
constexpr int kNv = 6 + kNumJoints;

using test::read_file;
using test::RunResult;
using test::shell_quote;
using test::write_file;

Eigen::VectorXd to_vector(const json& j) {
  Eigen::VectorXd v(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) v[i] = j[i].get<double>();
  return v;
}

Eigen::MatrixXd to_matrix(const json& j) {
  const std::size_t cols = j.empty() ? 0 : j[0].size();
  Eigen::MatrixXd A(j.size(), cols);
  for (std::size_t r = 0; r < j.size(); ++r) {
    EXPECT_EQ(j[r].size(), cols) << "row " << r;
    for (std::size_t c = 0; c < cols; ++c) A(r, c) = j[r][c].get<double>();
  }
  return A;
}

// equal sizes and bit-identical entries
bool identical(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && a == b;
}

// what follows the label on the line of a text report that starts with `label`
std::string report_value(const std::string& text, const std::string& label) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::size_t start = line.find_first_not_of(' ');
    if (start == std::string::npos || line.compare(start, label.size(), label) != 0) continue;
    const std::size_t value = line.find_first_not_of(' ', start + label.size());
    return value == std::string::npos ? "" : line.substr(value);
  }
  return "";
}

json to_json(const Eigen::VectorXd& v) {
  json j = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) j.push_back(v[i]);
  return j;
}

// a state file for the default robot: base pose, joint angles and velocities, optional u
struct StateSpec {
  Vec3 r0 = Vec3::Zero();
  Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(kNumJoints);
  Eigen::VectorXd zeta = Eigen::VectorXd::Zero(kNv);
  Eigen::VectorXd u;  // empty: no `u` key

  json to_json() const {
    json j;
    j["base_position"] = {r0.x(), r0.y(), r0.z()};
    j["base_quaternion"] = {q0.w(), q0.x(), q0.y(), q0.z()};
    j["joint_angles"] = uvms::to_json(phi);
    j["joint_velocities"] = uvms::to_json(zeta.tail(kNumJoints));
    j["base_velocity"] = uvms::to_json(zeta.head(6));
    if (u.size() > 0) j["u"] = uvms::to_json(u);
    return j;
  }
};

StateSpec random_state(std::mt19937& rng) {
  StateSpec s;
  s.r0 = test::random_vec3(rng, 1.0);
  s.q0 = test::random_quaternion(rng);
  for (int j = 0; j < kNumJoints; ++j) s.phi[j] = test::uniform(rng, -M_PI, M_PI);
  s.zeta.head<3>() = test::random_vec3(rng, 0.3);
  s.zeta.segment<3>(3) = test::random_vec3(rng, 0.5);
  for (int j = 0; j < kNumJoints; ++j) s.zeta[6 + j] = test::uniform(rng, -1.0, 1.0);
  s.u.resize(kNv);
  s.u.head<3>() = test::random_vec3(rng, 20.0);
  s.u.segment<3>(3) = test::random_vec3(rng, 5.0);
  for (int j = 0; j < kNumJoints; ++j) s.u[6 + j] = test::uniform(rng, -1.0, 1.0);
  return s;
}

// runs the built uvms tool in a fresh temporary directory of its own
class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
#ifndef UVMS_APP_PATH
    GTEST_SKIP() << "the uvms tool is not built (UVMS_BUILD_APP=OFF)";
#else
    dir_ = test::make_temp_dir("uvms_cli_test");
#endif
  }

  void TearDown() override { test::remove_temp_dir(dir_); }

  // `uvms ARGS` with stdout and stderr captured
  RunResult run(const std::string& args) { return test::run_uvms(dir_, args); }

  // `uvms ARGS`, which must succeed and print JSON
  json run_json(const std::string& args) {
    const RunResult r = run(args);
    EXPECT_EQ(r.exit_code, 0) << "uvms " << args << "\n" << r.err;
    const json j = json::parse(r.out, nullptr, false);
    EXPECT_FALSE(j.is_discarded()) << "uvms " << args << " printed no JSON:\n" << r.out;
    return j;
  }

  // writes a file into the temporary directory; returns its quoted path
  std::string file(const std::string& name, const std::string& text) {
    write_file(dir_ / name, text);
    return shell_quote((dir_ / name).string());
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // `uvms dynamics MODEL --state <state> FLAGS` for a state given in code
  json dynamics(const StateSpec& state, const std::string& flags = "",
                const std::string& model = "paper_uvms") {
    const std::string state_file = file("state.json", state.to_json().dump());
    return run_json("dynamics " + model + " --state " + state_file + " " + flags);
  }

  fs::path dir_;
};

// a run that must fail as bad input with a message naming `what` (file and key)
void expect_bad_input(const RunResult& r, const std::vector<std::string>& what) {
  EXPECT_EQ(r.exit_code, kExitBadInput) << r.err;
  EXPECT_EQ(r.err.rfind("uvms: error: ", 0), 0u) << r.err;
  for (const std::string& w : what) EXPECT_NE(r.err.find(w), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(Cli, VersionIsTheProjectVersion) {
  const RunResult r = run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "0.1.0\n");
}

TEST_F(Cli, NoCommandIsAnError) {
  const RunResult r = run("");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(r.err.empty());
}

TEST_F(Cli, ModelCheckOfTheDefaultModelReportsMassAndNeutralBuoyancy) {
  const RunResult r = run("model check");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("124.8400"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("neutrally buoyant"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("NOT neutrally buoyant"), std::string::npos) << r.out;
  // the built-in model under both of its names, and the same model from its file
  EXPECT_EQ(run("model check default").out, r.out);
  const RunResult from_file =
      run("model check " + shell_quote(std::string(UVMS_SOURCE_DIR) + "/models/paper_uvms.yaml"));
  EXPECT_EQ(from_file.exit_code, 0) << from_file.err;
  EXPECT_NE(from_file.out.find("124.8400"), std::string::npos) << from_file.out;
}

TEST_F(Cli, ModelCheckJsonHasTheKeysAndConsistentTotals) {
  const json j = run_json("model check --json");
  for (const char* key : {"model", "source", "environment", "effects", "bodies", "totals",
                          "thrusters", "joints", "reference_configuration"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["model"], "paper_uvms");
  ASSERT_EQ(j["bodies"].size(), 7u);
  EXPECT_EQ(j["thrusters"].size(), 6u);
  EXPECT_EQ(j["joints"].size(), static_cast<std::size_t>(kNumJoints));
  for (const char* key : {"name", "mass", "volume", "displaced_mass", "weight_minus_buoyancy"}) {
    EXPECT_TRUE(j["bodies"][0].contains(key)) << key;
  }
  for (const char* key : {"name", "position", "direction", "thrust_range"}) {
    EXPECT_TRUE(j["thrusters"][0].contains(key)) << key;
  }
  for (const char* key : {"name", "arm", "axis", "torque_limit", "speed_limit"}) {
    EXPECT_TRUE(j["joints"][0].contains(key)) << key;
  }
  const json& ref = j["reference_configuration"];
  for (const char* key : {"joint_angles_deg", "tips", "center_of_mass", "center_of_buoyancy",
                          "trim_moment", "trimmed"}) {
    EXPECT_TRUE(ref.contains(key)) << key;
  }

  // totals are the sums over the bodies; the net buoyancy is (ρV − m)|g|
  const json& t = j["totals"];
  double mass = 0.0, volume = 0.0;
  for (const json& b : j["bodies"]) {
    mass += b["mass"].get<double>();
    volume += b["volume"].get<double>();
  }
  EXPECT_NEAR(t["mass"].get<double>(), 124.84, 1e-9);
  EXPECT_NEAR(t["mass"].get<double>(), mass, 1e-12);
  EXPECT_NEAR(t["volume"].get<double>(), volume, 1e-15);
  const double rho = j["environment"]["fluid_density"].get<double>();
  const double g = to_vector(j["environment"]["gravity"]).norm();
  EXPECT_NEAR(t["net_buoyancy"].get<double>(), (rho * volume - mass) * g, 1e-9);
  EXPECT_TRUE(t["neutrally_buoyant"].get<bool>());
  EXPECT_LE(std::abs(rho * volume - mass), 1e-6 * mass);

  // every thrust range has a reverse and a forward side; every joint axis is a unit vector
  for (const json& th : j["thrusters"]) {
    EXPECT_LT(th["thrust_range"][0].get<double>(), 0.0);
    EXPECT_GT(th["thrust_range"][1].get<double>(), 0.0);
  }
  for (const json& jt : j["joints"]) EXPECT_NEAR(to_vector(jt["axis"]).norm(), 1.0, 1e-12);
  // the text report's verdict on the trim is the JSON's
  const bool trimmed = ref["trimmed"].get<bool>();
  EXPECT_EQ(trimmed, to_vector(ref["trim_moment"]).norm() < 1e-6);
  const std::string text = run("model check").out;
  EXPECT_EQ(report_value(text, "trimmed").rfind(trimmed ? "yes" : "no", 0), 0u) << text;
}

// the arms are mirror images in the vehicle's x-z plane and the reference angles are opposite
TEST_F(Cli, ReferenceTipsAreMirrorImages) {
  const json j = run_json("model check --json");
  const json& tips = j["reference_configuration"]["tips"];
  ASSERT_EQ(tips.size(), 2u);
  EXPECT_EQ(tips[0]["arm"], "right");
  EXPECT_EQ(tips[1]["arm"], "left");
  const Eigen::VectorXd right = to_vector(tips[0]["position"]);
  const Eigen::VectorXd left = to_vector(tips[1]["position"]);
  ASSERT_EQ(right.size(), 3);
  ASSERT_EQ(left.size(), 3);
  EXPECT_NEAR(right.x(), left.x(), 1e-12);
  EXPECT_NEAR(right.y(), -left.y(), 1e-12);
  EXPECT_NEAR(right.z(), left.z(), 1e-12);
  EXPECT_GT(right.y(), 0.0);  // starboard is +y
  // the centre of mass lies in the plane of symmetry
  EXPECT_NEAR(to_vector(j["reference_configuration"]["center_of_mass"])[1], 0.0, 1e-12);
}

// the default robot is trimmed at its reference configuration (design §2): gravity and
// buoyancy give no moment about the vehicle's CoM, so the centres of mass and buoyancy are on
// one vertical
TEST_F(Cli, DefaultModelIsTrimmedAtTheReferenceConfiguration) {
  const json ref = run_json("model check --json")["reference_configuration"];
  EXPECT_TRUE(ref["trimmed"].get<bool>());
  EXPECT_LT(to_vector(ref["trim_moment"]).norm(), 1e-6);
  const Eigen::VectorXd com = to_vector(ref["center_of_mass"]);
  const Eigen::VectorXd cob = to_vector(ref["center_of_buoyancy"]);
  EXPECT_NEAR(com.x(), cob.x(), 1e-9);
  EXPECT_NEAR(com.y(), cob.y(), 1e-9);
  EXPECT_LT(cob.z(), com.z());  // buoyancy above gravity: statically stable in roll and pitch
}

// eq. 13 through the tool: M ζ̇ + bias = u; M symmetric positive definite; s = C ν_0 + D φ̇
// (eq. 8, closed forms against the sum over bodies); T = ½ ζᵀ M ζ; drag only dissipates
TEST_F(Cli, DynamicsSatisfiesTheEquationOfMotion) {
  std::mt19937 rng(41);
  for (int n = 0; n < 3; ++n) {
    const StateSpec s = random_state(rng);
    const json j = dynamics(s);
    for (const char* key : {"model", "effects", "nv", "M", "bias", "u", "zeta_dot", "momentum", "C",
                            "D", "external_wrench", "kinetic_energy", "drag_power", "tips"}) {
      ASSERT_TRUE(j.contains(key)) << key;
    }
    ASSERT_EQ(j["nv"].get<int>(), kNv);
    for (const char* key : {"added_mass", "drag", "gravity", "buoyancy"}) {
      EXPECT_TRUE(j["effects"][key].get<bool>()) << key;
    }
    const Eigen::MatrixXd M = to_matrix(j["M"]);
    const Eigen::VectorXd bias = to_vector(j["bias"]), u = to_vector(j["u"]);
    const Eigen::VectorXd zeta_dot = to_vector(j["zeta_dot"]);
    ASSERT_EQ(M.rows(), kNv);
    ASSERT_EQ(M.cols(), kNv);
    ASSERT_EQ(bias.size(), kNv);
    ASSERT_EQ(zeta_dot.size(), kNv);
    EXPECT_TRUE(identical(u, s.u)) << u.transpose();  // full precision both ways

    const Eigen::VectorXd lhs = M * zeta_dot + bias;
    EXPECT_LT((lhs - u).norm(), 1e-9 * std::max({u.norm(), bias.norm(), (M * zeta_dot).norm()}));
    EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);

    const Eigen::MatrixXd C = to_matrix(j["C"]), D = to_matrix(j["D"]);
    ASSERT_EQ(C.rows(), 6);
    ASSERT_EQ(C.cols(), 6);
    ASSERT_EQ(D.rows(), 6);
    ASSERT_EQ(D.cols(), kNumJoints);
    const Eigen::VectorXd momentum = to_vector(j["momentum"]);
    const Eigen::VectorXd s_closed = C * s.zeta.head(6) + D * s.zeta.tail(kNumJoints);
    EXPECT_LT(test::relative_error(momentum, s_closed), 1e-9);

    const double T = j["kinetic_energy"].get<double>();
    EXPECT_NEAR(T, 0.5 * s.zeta.dot(M * s.zeta), 1e-9 * T);
    EXPECT_LE(j["drag_power"].get<double>(), 0.0);
    EXPECT_EQ(j["tips"].size(), 2u);
  }
}

// moving the base by d moves both end-tips by d and leaves their attitudes alone
TEST_F(Cli, TipsFollowTheBase) {
  std::mt19937 rng(42);
  StateSpec s = random_state(rng);
  const json a = dynamics(s);
  const Vec3 d(0.3, -0.2, 0.5);
  s.r0 += d;
  const json b = dynamics(s);
  ASSERT_EQ(a["tips"].size(), 2u);
  ASSERT_EQ(b["tips"].size(), 2u);
  for (int arm = 0; arm < 2; ++arm) {
    const Eigen::VectorXd pa = to_vector(a["tips"][arm]["position"]);
    const Eigen::VectorXd pb = to_vector(b["tips"][arm]["position"]);
    EXPECT_LT((pb - pa - d).norm(), 1e-12) << arm;
    EXPECT_LT((to_vector(b["tips"][arm]["rpy"]) - to_vector(a["tips"][arm]["rpy"])).norm(), 1e-12);
  }
}

// with drag, gravity and buoyancy off the bias is the velocity-product term N ζ: zero at rest,
// even and homogeneous of degree two in ζ; with drag on (|v| v is odd in ζ) it is not even
TEST_F(Cli, BiasWithoutExternalForcesIsTheVelocityProduct) {
  const std::string flags = "--no-drag --no-gravity --no-buoyancy";
  std::mt19937 rng(43);
  StateSpec s = random_state(rng);

  StateSpec rest = s;
  rest.zeta.setZero();
  const json j0 = dynamics(rest, flags);
  EXPECT_FALSE(j0["effects"]["drag"].get<bool>());
  EXPECT_FALSE(j0["effects"]["gravity"].get<bool>());
  EXPECT_FALSE(j0["effects"]["buoyancy"].get<bool>());
  EXPECT_TRUE(j0["effects"]["added_mass"].get<bool>());
  EXPECT_LT(to_vector(j0["bias"]).norm(), 1e-12);

  const Eigen::VectorXd b1 = to_vector(dynamics(s, flags)["bias"]);
  StateSpec twice = s, reversed = s;
  twice.zeta *= 2.0;
  reversed.zeta *= -1.0;
  const Eigen::VectorXd b2 = to_vector(dynamics(twice, flags)["bias"]);
  const Eigen::VectorXd bm = to_vector(dynamics(reversed, flags)["bias"]);
  EXPECT_GT(b1.norm(), 1e-6);
  EXPECT_LT(test::relative_error(b2, Eigen::VectorXd(4.0 * b1)), 1e-9);
  EXPECT_LT(test::relative_error(bm, b1), 1e-9);

  const Eigen::VectorXd d1 = to_vector(dynamics(s, "--no-gravity --no-buoyancy")["bias"]);
  const Eigen::VectorXd dm = to_vector(dynamics(reversed, "--no-gravity --no-buoyancy")["bias"]);
  EXPECT_GT(test::relative_error(dm, d1), 1e-6);

  // without added mass M is the rigid bodies' alone: the entrained fluid's share M − M_rigid
  // is positive semidefinite and not zero
  const Eigen::MatrixXd M = to_matrix(dynamics(s, flags)["M"]);
  const json rigid = dynamics(s, flags + " --no-added-mass");
  EXPECT_FALSE(rigid["effects"]["added_mass"].get<bool>());
  const Eigen::MatrixXd fluid = M - to_matrix(rigid["M"]);
  const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(fluid).eigenvalues();
  EXPECT_GE(eig.minCoeff(), -1e-12 * M.norm());
  EXPECT_GT(fluid.trace(), 1.0);
}

// at rest with u = 0 the external wrench is gravity and buoyancy alone: its force is the net
// weight (m − ρV) g, zero for the neutrally buoyant default robot, and the bias's base rows are
// minus that wrench taken about r_0 (inverse dynamics against the sum of the body forces)
TEST_F(Cli, ExternalWrenchAtRestIsTheNetWeight) {
  const json check = run_json("model check --json");
  const double mass = check["totals"]["mass"].get<double>();
  const double volume = check["totals"]["volume"].get<double>();
  const double rho = check["environment"]["fluid_density"].get<double>();
  const Vec3 g = to_vector(check["environment"]["gravity"]);
  const double weight = mass * g.norm();

  std::mt19937 rng(44);
  for (int n = 0; n < 3; ++n) {
    StateSpec s = random_state(rng);
    s.zeta.setZero();
    s.u = Eigen::VectorXd::Zero(kNv);
    const json j = dynamics(s);
    const Eigen::VectorXd w = to_vector(j["external_wrench"]);
    const Eigen::VectorXd bias = to_vector(j["bias"]);
    ASSERT_EQ(w.size(), 6);
    ASSERT_EQ(bias.size(), kNv);
    EXPECT_LT((w.head<3>() - (mass - rho * volume) * g).norm(), 1e-9 * weight);
    EXPECT_LT(w.head<3>().norm(), 1e-9);  // N
    const Vec3 f = w.head<3>(), n0 = w.segment<3>(3) - s.r0.cross(f);
    EXPECT_LT((bias.head<3>() + f).norm(), 1e-9 * weight);
    EXPECT_LT((bias.segment<3>(3) + n0).norm(), 1e-9 * weight);
  }
}

// the base part of u enters the external wrench moved to the inertial origin
TEST_F(Cli, ExternalWrenchIncludesTheBaseInput) {
  std::mt19937 rng(45);
  StateSpec s = random_state(rng);
  const Eigen::VectorXd u = s.u;
  const Eigen::VectorXd with_u = to_vector(dynamics(s)["external_wrench"]);
  s.u.setZero();
  const Eigen::VectorXd without_u = to_vector(dynamics(s)["external_wrench"]);
  const Vec3 f0 = u.head<3>();
  Eigen::VectorXd expected(6);
  expected << f0, u.segment<3>(3) + s.r0.cross(f0);
  EXPECT_LT((with_u - without_u - expected).norm(), 1e-9 * expected.norm());
}

// --u overrides the state file's u; without either u is zero
TEST_F(Cli, InputFromAUFile) {
  std::mt19937 rng(46);
  StateSpec s = random_state(rng);
  const Eigen::VectorXd u = s.u;
  s.u.resize(0);
  EXPECT_TRUE(identical(to_vector(dynamics(s)["u"]), Eigen::VectorXd::Zero(kNv)));
  const std::string u_file = file("u.json", json{{"u", to_json(u)}}.dump());
  EXPECT_TRUE(identical(to_vector(dynamics(s, "--u " + u_file)["u"]), u));
  s.u = -u;
  const std::string array_file = file("u_array.json", to_json(u).dump());
  EXPECT_TRUE(identical(to_vector(dynamics(s, "--u " + array_file)["u"]), u));
}

// ---- bad input ------------------------------------------------------------------------------

TEST_F(Cli, MissingStateFile) {
  const std::string missing = path("no_such_state.json");
  expect_bad_input(run("dynamics paper_uvms --state " + shell_quote(missing)), {missing});
}

TEST_F(Cli, WrongSizedJointAngles) {
  json j = StateSpec{}.to_json();
  j["joint_angles"] = {0.0, 0.1, 0.2, 0.3, 0.4};
  file("state.json", j.dump(2));
  expect_bad_input(run("dynamics paper_uvms --state " + shell_quote(path("state.json"))),
                   {path("state.json"), "joint_angles"});
}

TEST_F(Cli, UnknownKeyInTheStateFile) {
  json j = StateSpec{}.to_json();
  j["base_positon"] = {0.0, 0.0, 0.0};
  file("state.json", j.dump(2));
  expect_bad_input(run("dynamics paper_uvms --state " + shell_quote(path("state.json"))),
                   {path("state.json"), "base_positon"});
}

TEST_F(Cli, NonUnitQuaternion) {
  json j = StateSpec{}.to_json();
  j["base_quaternion"] = {1.0, 0.1, 0.0, 0.0};
  file("state.json", j.dump(2));
  expect_bad_input(run("dynamics paper_uvms --state " + shell_quote(path("state.json"))),
                   {path("state.json"), "base_quaternion"});
}

TEST_F(Cli, WrongSizedUFile) {
  const std::string state = file("state.json", StateSpec{}.to_json().dump());
  file("u.json", "[1, 2, 3]");
  expect_bad_input(
      run("dynamics paper_uvms --state " + state + " --u " + shell_quote(path("u.json"))),
      {path("u.json"), "u"});
}

TEST_F(Cli, NonexistentModelFile) {
  const std::string state = file("state.json", StateSpec{}.to_json().dump());
  const std::string missing = path("no_such_model.yaml");
  expect_bad_input(run("dynamics " + shell_quote(missing) + " --state " + state), {missing});
  expect_bad_input(run("model check " + shell_quote(missing)), {missing});
}

TEST_F(Cli, InvalidModelFileNamesTheKey) {
  std::string yaml = read_file(fs::path(UVMS_SOURCE_DIR) / "models" / "paper_uvms.yaml");
  const std::size_t at = yaml.find("mass: 104.52");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, std::string("mass: 104.52").size(), "mass: -1.0");
  const std::string model = file("bad.yaml", yaml);
  expect_bad_input(run("model check " + model), {path("bad.yaml"), "mass"});
}

TEST_F(Cli, UnknownFlagAndMissingStateOption) {
  const std::string state = file("state.json", StateSpec{}.to_json().dump());
  const RunResult unknown = run("dynamics paper_uvms --state " + state + " --no-friction");
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.err.find("--no-friction"), std::string::npos) << unknown.err;
  EXPECT_TRUE(unknown.out.empty()) << unknown.out;
  const RunResult no_state = run("dynamics paper_uvms");
  EXPECT_NE(no_state.exit_code, 0);
  EXPECT_NE(no_state.err.find("--state"), std::string::npos) << no_state.err;
}

}  // namespace
}  // namespace uvms

namespace uvms {
namespace {

// `uvms run` writes the log and the summary, prints the table and exits 0 (a missed band is a
// result, not an error)
TEST_F(Cli, RunWritesTheLogTheSummaryAndTheTable) {
  const fs::path out = dir_ / "run";
  const RunResult r = run("run case1 --set duration=2 --out " + shell_quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("base attitude error (rad)"), std::string::npos) << r.out;
  const std::string csv = read_file(out / "log.csv");
  EXPECT_EQ(csv.rfind("t_s,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 41);  // header + ticks at 0 … 2 s
  const json summary = json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(summary["settings"]["overrides"][0], "duration=2");
  // a tracker noise of 0.05 rad, far beyond what the gains can hold, misses bands: exit 0 still
  const RunResult noisy =
      run("run case1 --set duration=2 --set sensors.attitude_noise=0.05 --out " +
          shell_quote((dir_ / "noisy").string()));
  EXPECT_EQ(noisy.exit_code, 0) << noisy.err;
  EXPECT_FALSE(json::parse(read_file(dir_ / "noisy" / "summary.json"))["passed"].get<bool>());
}

TEST_F(Cli, RunWithABadOverrideOrScenarioFails) {
  RunResult r = run("run case1 --set controller.rac.wdot=true --out x");
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.err.find("--set: controller.rac.wdot: unknown key"), std::string::npos) << r.err;
  r = run("run case1 --set controller.rac.wdot_term=maybe --out x");
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.err.find("controller.rac.wdot_term"), std::string::npos) << r.err;
  r = run("run case1 --set duration --out x");
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.err.find("KEY=VALUE"), std::string::npos) << r.err;
  r = run("run no_such_scenario.yaml");
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.err.find("no_such_scenario.yaml"), std::string::npos) << r.err;
}

TEST_F(Cli, ExportMjcfWritesTheFileOrStandardOutput) {
  const RunResult to_file = run("export mjcf paper_uvms -o " + shell_quote(path("robot.xml")));
  ASSERT_EQ(to_file.exit_code, 0) << to_file.err;
  EXPECT_TRUE(to_file.out.empty()) << to_file.out;
  const std::string xml = read_file(path("robot.xml"));
  EXPECT_NE(xml.find("<mujoco model=\"paper_uvms\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("gravity=\"0 0 9.81\""), std::string::npos);
  const RunResult to_stdout = run("export mjcf paper_uvms");
  ASSERT_EQ(to_stdout.exit_code, 0) << to_stdout.err;
  EXPECT_EQ(to_stdout.out, xml);
  const RunResult flags = run("export mjcf default --fluid --no-gravity --timestep 0.002");
  ASSERT_EQ(flags.exit_code, 0) << flags.err;
  EXPECT_NE(flags.out.find("fluidshape=\"ellipsoid\""), std::string::npos);
  EXPECT_NE(flags.out.find("gravity=\"0 0 0\""), std::string::npos);
  EXPECT_NE(flags.out.find("timestep=\"0.002\""), std::string::npos);
}

// any length of arm exports; one longer than MuJoCo 2.2's XML parser reads gets a warning on
// standard error, and a short one none
TEST_F(Cli, ExportMjcfOfALongChainWarnsOfMujocosDepthLimit) {
  const RunResult chain = run("export mjcf " + file("chain.yaml", test::chain_model_yaml(2000)) +
                              " -o " + shell_quote(path("chain.xml")));
  ASSERT_EQ(chain.exit_code, 0) << chain.err;
  const std::string xml = read_file(path("chain.xml"));
  EXPECT_NE(xml.rfind("</mujoco>\n"), std::string::npos);
  EXPECT_NE(chain.err.find("warning: arm 'chain' has 2000 joints"), std::string::npos) << chain.err;
  const RunResult shorter = run("export mjcf " + file("short.yaml", test::chain_model_yaml(95)));
  ASSERT_EQ(shorter.exit_code, 0) << shorter.err;
  EXPECT_EQ(shorter.err, "");
}

TEST_F(Cli, ExportMjcfOfABadModelOrWithoutAFormatFails) {
  const std::string missing = path("no_such_model.yaml");
  expect_bad_input(run("export mjcf " + shell_quote(missing)), {missing});
  EXPECT_NE(run("export paper_uvms").exit_code, 0);
  EXPECT_NE(run("export mjcf paper_uvms --timestep 0").exit_code, 0);
}

}  // namespace
}  // namespace uvms
