// MJCF export without MuJoCo: the document's structure, numbers that read back exactly, escaped
// names, the fluid and gravity switches and the errors. tests/mujoco/ loads the same documents in
// MuJoCo and checks the dynamics.
#include "uvms/io/mjcf_export.hpp"

#include <gtest/gtest.h>

#include <string>

#include "test_models.hpp"
#include "uvms/io/model_io.hpp"
#include "uvms/model/error.hpp"

namespace uvms {
namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

bool has(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

class MjcfOnModel : public ::testing::TestWithParam<std::string> {};

// one body and one inertial per body, a hinge per joint, a site per thruster and per end-tip,
// every body closed, and the options the cross-check relies on
TEST_P(MjcfOnModel, HasEveryBodyJointAndSite) {
  const Model model = test::load_test_model(GetParam());
  const std::string xml = to_mjcf(model);
  EXPECT_EQ(count(xml, "<body "), model.nbodies());
  EXPECT_EQ(count(xml, "</body>"), model.nbodies());
  EXPECT_EQ(count(xml, "<inertial "), model.nbodies());
  EXPECT_EQ(count(xml, "type=\"hinge\""), model.njoints());
  EXPECT_EQ(count(xml, "<freejoint "), 1);
  EXPECT_EQ(count(xml, "<site name="), static_cast<int>(model.thrusters.size()) + model.narms());
  for (const Body& b : model.bodies) EXPECT_TRUE(has(xml, "<body name=\"" + b.name + "\""));
  for (const Joint& j : model.joints) EXPECT_TRUE(has(xml, "<joint name=\"" + j.name + "\""));
  EXPECT_TRUE(has(xml, "inertiafromgeom=\"false\""));
  EXPECT_TRUE(has(xml, "integrator=\"RK4\""));
  EXPECT_TRUE(has(xml, "timestep=\"0.001\""));
  EXPECT_TRUE(has(xml, "contype=\"0\" conaffinity=\"0\""));
  EXPECT_TRUE(has(xml, "<flag contact=\"disable\"/>"));
  EXPECT_EQ(count(xml, "<!--"), count(xml, "-->"));
}

INSTANTIATE_TEST_SUITE_P(Models, MjcfOnModel, ::testing::ValuesIn(test::test_model_names()));

// the model's own numbers, in their shortest exact form: a skewed axis, a full inertia and
// added mass left out
TEST(Mjcf, WritesTheModelsNumbersExactly) {
  const std::string xml = to_mjcf(test::load_test_model("single_arm_5dof"));
  EXPECT_TRUE(has(xml, "axis=\"0 0.6 0.8\""));
  EXPECT_TRUE(has(xml, "fullinertia=\"0.002439 0.003558 0.001569 0 -0.001492 0\""));
  EXPECT_TRUE(has(xml, "<inertial pos=\"0.125 0 0.004\" mass=\"1.8\""));
  EXPECT_TRUE(has(xml, "size=\"0.435 0.32 0.1675\""));
  EXPECT_TRUE(has(xml, "fromto=\"0 0 0 0.12 0 0.16\" size=\"0.03\""));
  EXPECT_FALSE(has(xml, "0.3823"));  // link 4's added mass
}

TEST(Mjcf, GravityFollowsTheModelAndItsEffects) {
  Model model = default_model();
  model.environment.gravity = Vec3(0.0, 0.0, 9.80665);
  EXPECT_TRUE(has(to_mjcf(model), "gravity=\"0 0 9.80665\""));
  model.effects.gravity = false;
  EXPECT_TRUE(has(to_mjcf(model), "gravity=\"0 0 0\""));
}

TEST(Mjcf, FluidSwitchesOnMujocosEllipsoidModel) {
  const Model model = default_model();
  const std::string off = to_mjcf(model);
  EXPECT_TRUE(has(off, "density=\"0\" viscosity=\"0\""));
  EXPECT_FALSE(has(off, "fluidshape=\"ellipsoid\"/>"));
  MjcfOptions options;
  options.fluid = true;
  options.timestep = 5e-4;
  const std::string on = to_mjcf(model, options);
  EXPECT_TRUE(has(on, "density=\"1000\" viscosity=\"0\""));
  EXPECT_TRUE(has(on, "<geom contype=\"0\" conaffinity=\"0\" fluidshape=\"ellipsoid\"/>"));
  EXPECT_TRUE(has(on, "timestep=\"0.0005\""));
}

TEST(Mjcf, EscapesNames) {
  Model model = default_model();
  model.name = "a<b>&\"c\" -- d";
  model.bodies[1].name = "link's";
  const std::string xml = to_mjcf(model);
  EXPECT_TRUE(has(xml, "<mujoco model=\"a&lt;b&gt;&amp;&quot;c&quot; -- d\">"));
  EXPECT_TRUE(has(xml, "<body name=\"link&apos;s\""));
  // a comment may not contain "--"
  EXPECT_TRUE(has(xml, "<!-- a<b>&\"c\" - - d: exported by uvms"));
}

TEST(Mjcf, Errors) {
  Model model = default_model();
  model.joints[0].name = model.bodies[0].name + "_free";  // the free joint's name
  EXPECT_THROW(to_mjcf(model), InputError);
  MjcfOptions options;
  options.timestep = 0.0;
  EXPECT_THROW(to_mjcf(default_model(), options), std::invalid_argument);
  model = default_model();
  model.bodies[2].mass = -1.0;
  EXPECT_THROW(to_mjcf(model), InputError);
}

}  // namespace
}  // namespace uvms
