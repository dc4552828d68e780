// State files (JSON): valid files in every spelling, and one test per kind of bad input, each
// checking that the message names the source, the key and the line.
#include "uvms/io/state_io.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <string>

#include "input_error_check.hpp"
#include "uvms/io/model_io.hpp"
#include "uvms/math/rotation.hpp"
#include "uvms/model/error.hpp"

namespace uvms {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const std::string kSource = "bad.json";

// a valid state of the default model, one key a line (line 1 is the brace)
const std::string kState = R"({
  "base_position": [0.1, -0.2, 0.3],
  "base_quaternion": [1.0, 0.0, 0.0, 0.0],
  "joint_angles_deg": [0, -100, 100, 0, 100, -100],
  "joint_velocities": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6],
  "base_velocity": [0.01, 0.02, 0.03, 0.04, 0.05, 0.06],
  "u": [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
}
)";

// kState with the first occurrence of `from` replaced by `to`
std::string edit(const std::string& from, const std::string& to, std::string base = kState) {
  const std::size_t pos = base.find(from);
  if (pos == std::string::npos) {
    ADD_FAILURE() << "'" << from << "' not found";
    return base;
  }
  return base.replace(pos, from.size(), to);
}

// parse_state(text, "bad.json") throws InputError with this key and line, and a message that
// reads "bad.json:LINE: KEY: ..." and contains `what`
::testing::AssertionResult fails_with(const std::string& text, const std::string& key, int line,
                                      const std::string& what) {
  static const Model model = default_model();
  return test::throws_input_error(
      [&] {
        Eigen::VectorXd u;
        parse_state(text, kSource, model, &u);
      },
      kSource, key, line, what);
}

TEST(StateIo, ParsesEveryField) {
  const Model model = default_model();
  Eigen::VectorXd u;
  const State s = parse_state(kState, "s.json", model, &u);
  EXPECT_TRUE(s.r0.isApprox(Vec3(0.1, -0.2, 0.3)));
  EXPECT_TRUE(s.q0.isApprox(Eigen::Quaterniond::Identity()));
  ASSERT_EQ(s.phi.size(), 6);
  EXPECT_NEAR(s.phi[1], -100.0 * kDeg, 1e-12);
  ASSERT_EQ(s.zeta.size(), 12);
  EXPECT_DOUBLE_EQ(s.zeta[0], 0.01);  // ṙ_0
  EXPECT_DOUBLE_EQ(s.zeta[5], 0.06);  // ω_0
  EXPECT_DOUBLE_EQ(s.zeta[6], 0.1);   // φ̇
  EXPECT_DOUBLE_EQ(s.zeta[11], 0.6);
  ASSERT_EQ(u.size(), 12);
  EXPECT_DOUBLE_EQ(u[11], 12.0);
}

TEST(StateIo, AttitudeSpellings) {
  const Model model = default_model();
  const Vec3 rpy(0.1, -0.2, 0.3);
  const Eigen::Quaterniond q(rpy_to_matrix(rpy));

  // quaternion [w, x, y, z]
  std::ostringstream quat;
  quat << std::setprecision(17) << "\"base_quaternion\": [" << q.w() << ", " << q.x() << ", "
       << q.y() << ", " << q.z() << "]";
  State s =
      parse_state(edit("\"base_quaternion\": [1.0, 0.0, 0.0, 0.0]", quat.str()), "s.json", model);
  EXPECT_TRUE(s.q0.toRotationMatrix().isApprox(rpy_to_matrix(rpy), 1e-12));
  EXPECT_NEAR(s.q0.norm(), 1.0, 1e-15);  // normalised

  // rpy in radians and degrees
  s = parse_state(
      edit("\"base_quaternion\": [1.0, 0.0, 0.0, 0.0]", "\"base_rpy\": [0.1, -0.2, 0.3]"), "s.json",
      model);
  EXPECT_TRUE(s.q0.toRotationMatrix().isApprox(rpy_to_matrix(rpy), 1e-12));
  s = parse_state(edit("\"base_quaternion\": [1.0, 0.0, 0.0, 0.0]", "\"base_rpy_deg\": [0, 0, 90]"),
                  "s.json", model);
  EXPECT_TRUE(s.q0.toRotationMatrix().isApprox(rpy_to_matrix(Vec3(0, 0, 90 * kDeg)), 1e-12));

  // joint angles in radians
  s = parse_state(edit("\"joint_angles_deg\"", "\"joint_angles\""), "s.json", model);
  EXPECT_DOUBLE_EQ(s.phi[1], -100.0);
}

TEST(StateIo, InputDefaultsToZero) {
  const Model model = default_model();
  const std::string text = edit(",\n  \"u\": [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]", "");
  Eigen::VectorXd u = Eigen::VectorXd::Ones(3);
  parse_state(text, "s.json", model, &u);
  EXPECT_EQ(u.size(), 12);
  EXPECT_TRUE(u.isZero());
  EXPECT_NO_THROW(parse_state(kState, "s.json", model, nullptr));
}

TEST(StateIo, LoadsFromFile) {
  const std::string path = ::testing::TempDir() + "uvms_state.json";
  std::ofstream(path) << kState;
  const State s = load_state(path, default_model());
  EXPECT_TRUE(s.r0.isApprox(Vec3(0.1, -0.2, 0.3)));
}

// ---- bad input: one test per kind ------------------------------------------------------------

TEST(StateIoError, JsonSyntax) {
  EXPECT_TRUE(
      fails_with(edit("[0.1, -0.2, 0.3],", "[0.1, -0.2, 0.3]"), "", 3, "JSON syntax error"));
  EXPECT_TRUE(fails_with("", "", 1, "JSON syntax error"));
}

TEST(StateIoError, NotAnObject) {
  EXPECT_TRUE(fails_with("[1, 2]", "", 1, "expected a JSON object"));
}

TEST(StateIoError, MissingKey) {
  EXPECT_TRUE(fails_with(edit("  \"joint_velocities\": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6],\n", ""),
                         "joint_velocities", 0, "missing required key"));
  EXPECT_TRUE(fails_with(edit("\"joint_angles_deg\"", "\"angles\""), "angles", 4, "unknown key"));
  EXPECT_TRUE(fails_with(edit("  \"joint_angles_deg\": [0, -100, 100, 0, 100, -100],\n", ""),
                         "joint_angles", 0, "give one of joint_angles, joint_angles_deg"));
  EXPECT_TRUE(fails_with(edit("  \"base_quaternion\": [1.0, 0.0, 0.0, 0.0],\n", ""),
                         "base_quaternion", 0,
                         "give one of base_quaternion, base_rpy, base_rpy_deg"));
}

TEST(StateIoError, UnknownKey) {
  EXPECT_TRUE(
      fails_with(edit("\"base_velocity\"", "\"base_velocty\""), "base_velocty", 6, "unknown key"));
}

TEST(StateIoError, DuplicateKey) {
  EXPECT_TRUE(fails_with(edit("  \"u\"", "  \"base_position\": [0, 0, 0],\n  \"u\""),
                         "base_position", 7, "duplicate key (first given at line 2)"));
}

TEST(StateIoError, TwoAttitudes) {
  EXPECT_TRUE(fails_with(
      edit("  \"joint_angles_deg\"", "  \"base_rpy\": [0, 0, 0],\n  \"joint_angles_deg\""),
      "base_rpy", 4, "give only one of base_quaternion, base_rpy, base_rpy_deg"));
  EXPECT_TRUE(fails_with(edit("  \"joint_velocities\"",
                              "  \"joint_angles\": [0, 0, 0, 0, 0, 0],\n  \"joint_velocities\""),
                         "joint_angles_deg", 4, "give only one of"));
}

TEST(StateIoError, WrongSize) {
  EXPECT_TRUE(fails_with(edit("[0, -100, 100, 0, 100, -100]", "[0, -100, 100, 0, 100]"),
                         "joint_angles_deg", 4,
                         "expected an array of 6 numbers, got an array of 5"));
  EXPECT_TRUE(fails_with(edit("[1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]", "[1, 2, 3, 4, 5, 6]"), "u",
                         7, "expected an array of 12 numbers"));
  EXPECT_TRUE(fails_with(edit("[0.1, -0.2, 0.3]", "0.1"), "base_position", 2,
                         "expected an array of 3 numbers, got a number"));
}

TEST(StateIoError, NotANumber) {
  EXPECT_TRUE(fails_with(edit("[0.1, -0.2, 0.3]", "[0.1, \"nan\", 0.3]"), "base_position[1]", 2,
                         "expected a number, got the string \"nan\""));
  EXPECT_TRUE(fails_with(edit("[0.01, 0.02,", "[0.01, true,"), "base_velocity[1]", 6,
                         "expected a number, got a boolean"));
  EXPECT_TRUE(fails_with(edit("[0.01, 0.02,", "[0.01, null,"), "base_velocity[1]", 6,
                         "expected a number, got a null"));
}

TEST(StateIoError, NonFinite) {
  EXPECT_TRUE(fails_with(edit("[0.1, -0.2, 0.3]", "[0.1, -0.2, 1e999]"), "", 2,
                         "bad number '1e999' (beyond the range of a double)"));
}

TEST(StateIoError, MagnitudesBeyondTheInputLimit) {
  // finite, but products of such numbers overflow (M, the bias, drag)
  EXPECT_TRUE(fails_with(edit("[0.01, 0.02, 0.03, 0.04, 0.05, 0.06]", "[1e308, 0, 0, 0, 0, 0]"),
                         "base_velocity[0]", 6, "magnitude 1e+308 beyond the limit of 1e+12"));
  Eigen::VectorXd u;
  EXPECT_NO_THROW(
      parse_state(edit("[0.1, -0.2, 0.3]", "[0.1, -0.2, 1e12]"), "ok", default_model(), &u));
}

TEST(StateIoError, LongInputsAreNotEchoed) {
  // a 100 000-digit number and a 1 MB string: a message of a few lines' length
  for (const std::string& bad : {std::string(100000, '1'), '"' + std::string(1 << 20, 'p') + '"'}) {
    try {
      Eigen::VectorXd u;
      parse_state(edit("[0.1, -0.2, 0.3]", "[0.1, -0.2, " + bad + "]"), kSource, default_model(),
                  &u);
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      EXPECT_LT(std::string(e.what()).size(), 300u) << std::string(e.what()).substr(0, 300);
    }
  }
}

TEST(StateIo, InputFiles) {
  const Model model = default_model();
  // a bare array or {"u": [...]}
  const Eigen::VectorXd u = parse_input("[1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]", "u.json", model);
  EXPECT_EQ(u[11], 12.0);
  EXPECT_EQ(parse_input(R"({"u": [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]})", "u.json", model), u);
  // errors as in state files: the source, the key, no library text
  for (const std::string& bad :
       {std::string("[NaN]"), std::string("[1e999, 0]"), std::string("[[[["), std::string(""),
        std::string("[1, 2]"), std::string(R"({"v": 1})")}) {
    try {
      parse_input(bad, "u.json", model);
      ADD_FAILURE() << "no InputError for " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "u.json") << bad;
      EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
    }
  }
  // only regular files: a device is refused at once
  try {
    load_input("/dev/zero", model);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a character device, not a u file"), std::string::npos)
        << e.what();
  }
}

TEST(StateIoError, NonUnitQuaternion) {
  EXPECT_TRUE(fails_with(edit("[1.0, 0.0, 0.0, 0.0]", "[1.0, 0.1, 0.0, 0.0]"), "base_quaternion", 3,
                         "must be a unit quaternion"));
}

TEST(StateIoError, UnreadableFile) {
  try {
    load_state("/nonexistent/state.json", default_model());
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/state.json");
    EXPECT_NE(std::string(e.what()).find("cannot read the state file"), std::string::npos);
  }
}

}  // namespace
}  // namespace uvms
