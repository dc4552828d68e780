// The paper's two experiments in closed loop (design §7): RAC meets the paper's bands, beats
// the kinematic baseline, is robust to model error, and the runs are reproducible.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "uvms/kinematics/kinematics.hpp"
#include "uvms/math/rotation.hpp"
#include "uvms/scenario/runner.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms {
namespace {

// the largest end-tip error of any arm and axis over the whole run
double worst_tip_error(const RunSummary& s) {
  double worst = 0.0;
  for (const ErrorMetrics& e : s.errors) {
    if (e.key.rfind("tip", 0) != 0) continue;
    for (double v : e.max_abs) worst = std::max(worst, v);
  }
  return worst;
}

bool tip_bands_met(const RunSummary& s) {
  for (const BandCheck& c : s.checks) {
    if (c.metric.rfind("tip", 0) == 0 && c.status != BandCheck::Status::kPass) return false;
  }
  return true;
}

RunSummary run(const std::string& name, const std::vector<std::string>& overrides = {}) {
  const Scenario sc = load_scenario(name, overrides);
  return run_scenario(sc).summarize(sc.bands);
}

class Experiment : public ::testing::TestWithParam<std::string> {};

TEST_P(Experiment, RacMeetsEveryBandOfThePaper) {
  const RunSummary s = run(GetParam());
  for (const BandCheck& c : s.checks) {
    EXPECT_NE(c.status, BandCheck::Status::kFail)
        << c.quantity << ": " << c.value << " > " << c.band;
    EXPECT_NE(c.status, BandCheck::Status::kNoData) << c.quantity;
  }
  EXPECT_TRUE(s.passed());
}

// the claim of the paper: coordinated control beats mapping the targets to joints by kinematics
TEST_P(Experiment, KinematicBaselineDoesMeasurablyWorseOnTheEndTips) {
  const double rac = worst_tip_error(run(GetParam()));
  const double baseline = worst_tip_error(run(GetParam(), {"controller.type=kinematic"}));
  EXPECT_GT(baseline, 2.0 * rac) << "RAC " << rac << " m, baseline " << baseline << " m";
}

// the paper's robustness claim: ±30 % error in the controller model's added mass and drag
TEST_P(Experiment, RacMeetsTheEndTipBandsWithThirtyPercentModelError) {
  for (const char* am : {"0.7", "1.3"}) {
    for (const char* drag : {"0.7", "1.3"}) {
      const RunSummary s = run(GetParam(), {std::string("controller.added_mass_scale=") + am,
                                            std::string("controller.drag_scale=") + drag});
      EXPECT_TRUE(tip_bands_met(s)) << "added mass x" << am << ", drag x" << drag;
    }
  }
}

// eq. 18 as printed (no −ΔW v term) lets the velocity-product part of the momentum rate pile up
// in the thrust: it runs, and diverges (design §4)
TEST_P(Experiment, PrintedEquation18RunsAndDiverges) {
  const RunSummary s = run(GetParam(), {"controller.rac.wdot_term=false"});
  EXPECT_GT(worst_tip_error(s), 0.1);
}

// the momentum-difference estimate of ṡ runs to the end; with the thrusters' dead band and the
// tracker's noise it does not hold the vehicle (design §4: a demand below the band edge is
// zeroed, the next ṡ carries no thrust, and the difference multiplies velocity noise by mass
// over T), where the model estimate does
TEST_P(Experiment, MomentumDifferenceEstimatorRunsAndIsWorseThanTheModelEstimate) {
  const RunSummary md = run(GetParam(), {"controller.rac.sdot_estimator=momentum_difference"});
  EXPECT_EQ(md.rows, 801);
  EXPECT_TRUE(std::isfinite(worst_tip_error(md)));
  EXPECT_GT(worst_tip_error(md), worst_tip_error(run(GetParam())));
}

INSTANTIATE_TEST_SUITE_P(Paper, Experiment, ::testing::Values("case1", "case2"));

TEST(Experiment, SameScenarioAndSeedGiveABitIdenticalLog) {
  const Scenario sc = load_scenario("case1", {"duration=5"});
  const RunLog a = run_scenario(sc), b = run_scenario(sc);
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.columns(), b.columns());
  EXPECT_EQ(std::memcmp(a.row(0), b.row(0), sizeof(double) * a.rows() * a.columns()), 0);
  // and the seed matters: the tracker noise differs
  const RunLog c = run_scenario(load_scenario("case1", {"duration=5", "seed=7"}));
  EXPECT_NE(std::memcmp(a.row(0), c.row(0), sizeof(double) * a.rows() * a.columns()), 0);
}

// a servo saturation shorter than a period (case 1's joints clamp for a few ms after the command
// change at t = 2.35 s) is logged as the fraction of the period's steps it lasted, and the
// summary's saturation time is their sum: a flag sampled at the ticks would report none
TEST(Experiment, BriefServoSaturationIsLoggedAsAFractionOfThePeriod) {
  const Scenario sc = load_scenario("case1", {"duration=5"});
  const RunLog log = run_scenario(sc);
  const int steps_per_tick = static_cast<int>(std::lround(sc.controller.period / sc.step));
  double total = 0.0;
  bool partial = false;
  for (int j = 0; j < sc.model.njoints(); ++j) {
    const int c = log.layout().sat_joint + j;
    double sum = 0.0;
    for (int r = 0; r < log.rows(); ++r) {
      const double v = log(r, c);
      ASSERT_GE(v, 0.0);
      ASSERT_LE(v, 1.0);
      // a whole number of steps
      EXPECT_NEAR(v * steps_per_tick, std::round(v * steps_per_tick), 1e-9);
      partial = partial || (v > 0.0 && v < 1.0);
      sum += v;
    }
    const RunSummary summary = log.summarize(sc.bands);
    EXPECT_NEAR(summary.joint_saturation[j].seconds, sum * sc.controller.period, 1e-12);
    total += sum;
  }
  EXPECT_TRUE(partial);
  EXPECT_GT(total, 0.0);
}

// the logged joint angles and vehicle pose are the true state: forward kinematics of them gives
// the logged true end-tips (what `uvms plot` relies on to draw the robot), and the first row
// holds the scenario's initial angles
TEST(Experiment, LoggedJointAnglesAndPoseReproduceTheLoggedTips) {
  const Scenario sc = load_scenario("case2", {"duration=3"});
  const RunLog log = run_scenario(sc);
  const RunLog::Layout& l = log.layout();
  const int nj = sc.model.njoints();
  for (int j = 0; j < nj; ++j) EXPECT_EQ(log(0, l.q + j), sc.joint_angles[j]) << j;
  Data data(sc.model);
  State state(sc.model);
  double moved = 0.0;
  for (int r = 0; r < log.rows(); ++r) {
    state.r0 = Vec3(log(r, l.base), log(r, l.base + 1), log(r, l.base + 2));
    state.q0 = Eigen::Quaterniond(
        rpy_to_matrix(Vec3(log(r, l.base + 3), log(r, l.base + 4), log(r, l.base + 5))));
    for (int j = 0; j < nj; ++j) state.phi[j] = log(r, l.q + j);
    forward_kinematics(sc.model, data, state);
    for (int a = 0; a < sc.model.narms(); ++a) {
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(data.tip_position[a][i], log(r, l.tip[a] + i), 1e-12) << r << " " << a;
      }
    }
    moved = std::max(moved, std::abs(log(r, l.q) - log(0, l.q)));
  }
  EXPECT_GT(moved, 1e-3);  // the right arm's first joint turns in case 2
}

}  // namespace
}  // namespace uvms
