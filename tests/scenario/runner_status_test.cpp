// How a run ends (issue 11): the runner stops at the first non-finite plant state with the log
// kept up to the last complete tick, stops on request, counts its numerical trouble, and a run
// whose log keeps only its last row reduces to the same summary as one that keeps every row.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "uvms/scenario/run_log.hpp"
#include "uvms/scenario/runner.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms {
namespace {

// every entry of every kept row is finite (NaN marks an entry a row left unset)
bool rows_finite(const RunLog& log) {
  for (int r = 0; r < log.rows(); ++r) {
    for (int c = 0; c < log.columns(); ++c) {
      if (!std::isfinite(log(r, c))) return false;
    }
  }
  return true;
}

TEST(RunnerStatus, ACompletedRunSaysSoAndCountsItsSteps) {
  const Scenario sc = load_scenario("case1", {"duration=2"});
  const RunLog log = run_scenario(sc);
  const RunStatus& st = log.status();
  EXPECT_EQ(st.outcome, RunStatus::Outcome::kCompleted);
  EXPECT_TRUE(st.message.empty());
  EXPECT_DOUBLE_EQ(st.t_stop, 2.0);
  EXPECT_EQ(st.steps, std::lround(2.0 / sc.step));
  EXPECT_EQ(st.nonfinite_states, 0);
  EXPECT_EQ(st.indefinite_pivots, 0);
  EXPECT_TRUE(log.summarize(sc.bands).status.completed());
}

TEST(RunnerStatus, StopsAtTheFirstNonFiniteStateWithTheLogKept) {
  // a current of 100 km/s: drag overflows within the first steps
  const Scenario sc = load_scenario("case1", {"current=[1e5, 0, 0]"});
  const RunLog log = run_scenario(sc);
  const RunStatus& st = log.status();
  ASSERT_EQ(st.outcome, RunStatus::Outcome::kNonFinite);
  EXPECT_EQ(st.nonfinite_states, 1);
  EXPECT_NE(st.message.find("the plant state became non-finite"), std::string::npos);
  EXPECT_GT(st.t_stop, 0.0);
  EXPECT_LT(st.t_stop, sc.duration);
  // the log ends at the last tick before the state went bad, every row complete and finite
  ASSERT_GE(log.rows(), 1);
  EXPECT_LE(log(log.rows() - 1, log.layout().t), st.t_stop);
  EXPECT_TRUE(rows_finite(log));
  // the summary says so and fails
  const RunSummary summary = log.summarize(sc.bands);
  EXPECT_FALSE(summary.passed());
  EXPECT_NE(summary.json().find("\"outcome\": \"non_finite\""), std::string::npos);
}

TEST(RunnerStatus, ADivergingButFiniteRunCompletesWithItsBandsFailed) {
  // eq. 18 as printed (no W-rate term) diverges within finite numbers (README, docs/results.md)
  const Scenario sc = load_scenario("case1", {"controller.rac.wdot_term=false", "duration=10"});
  const RunLog log = run_scenario(sc);
  EXPECT_EQ(log.status().outcome, RunStatus::Outcome::kCompleted);
  EXPECT_FALSE(log.summarize(sc.bands).passed());
}

TEST(RunnerStatus, CountsTheControllersEvents) {
  // the base limits tight enough to act on case 1's start: ticks clamped, reported in summary.json
  const Scenario limited = load_scenario("case1", {"duration=2", "controller.rac.clamp_base=true",
                                                   "controller.rac.base_limits.accel=1e-6"});
  const RunLog a = run_scenario(limited);
  EXPECT_GT(a.status().base_limited_ticks, 0);
  EXPECT_LE(a.status().base_limited_ticks, a.rows());
  EXPECT_EQ(a.status().ik_unconverged_ticks, 0);
  EXPECT_NE(a.summarize(limited.bands)
                .json()
                .find("\"base_limited_ticks\": " + std::to_string(a.status().base_limited_ticks)),
            std::string::npos);
  // the kinematic baseline sent beyond its arms' reach (which the loader would refuse): every
  // tick once the paths leave it
  Scenario far = load_scenario("case1", {"duration=2", "controller.type=kinematic",
                                         "trajectory.start=0.5", "trajectory.duration=0.5"});
  far.trajectory.displacement.assign(far.model.narms(), Vec3(100.0, 0.0, 0.0));
  const RunLog far_log = run_scenario(far);
  const RunStatus& st = far_log.status();
  EXPECT_GT(st.ik_unconverged_ticks, 20);  // at least t = 1 to 2
  EXPECT_LT(st.ik_unconverged_ticks, 40);  // not t < 0.5, where the tips hold still
  EXPECT_EQ(st.base_limited_ticks, 0);
  EXPECT_EQ(st.sr_damped_ticks, 0);
}

// a controller that fails at its fourth tick, as a Python controller that raises would
class FailingController : public Controller {
 public:
  explicit FailingController(const Scenario& sc) : inner_(make_controller(sc)) {}
  const ControlCommand& update(const Measurement& m, int k, double t) override {
    if (k == 3) throw std::runtime_error("gain table exhausted");
    return inner_->update(m, k, t);
  }

 private:
  std::unique_ptr<Controller> inner_;
};

TEST(RunnerStatus, AControllerThatThrowsStopsTheRunWithTheLogKept) {
  const Scenario sc = load_scenario("case1", {"duration=2"});
  FailingController controller(sc);
  const RunLog log = run_scenario(sc, controller);
  const RunStatus& st = log.status();
  EXPECT_EQ(st.outcome, RunStatus::Outcome::kControllerError);
  EXPECT_EQ(st.message, "the controller failed at tick 3 (t = 0.15 s): gain table exhausted");
  EXPECT_DOUBLE_EQ(st.t_stop, 0.15);
  EXPECT_EQ(log.rows(), 3);  // ticks 0, 1, 2
  EXPECT_TRUE(rows_finite(log));
  EXPECT_NE(log.summarize(sc.bands).json().find("\"outcome\": \"controller_error\""),
            std::string::npos);
}

TEST(RunnerStatus, StopsWhenAsked) {
  const Scenario sc = load_scenario("case1");
  std::atomic<bool> stop{false};
  int rows = 0;
  const RunLog log = run_scenario(
      sc, {},
      [&](const RunLog&, int row) {
        rows = row + 1;
        if (row == 10) stop = true;  // as a signal handler would, during the run
      },
      RunLog::Rows::kAll, &stop);
  EXPECT_EQ(log.status().outcome, RunStatus::Outcome::kInterrupted);
  EXPECT_EQ(log.rows(), 11);
  EXPECT_EQ(rows, 11);
  EXPECT_DOUBLE_EQ(log.status().t_stop, 10 * sc.controller.period);
  EXPECT_FALSE(log.summarize(sc.bands).passed());
}

TEST(RunnerStatus, KeepingOnlyTheLastRowGivesTheSameSummary) {
  // one reduction, folded as the rows arrive or over the kept rows: the same bytes
  for (const char* name : {"case1", "case2"}) {
    const Scenario sc = load_scenario(name, {"duration=25"});
    const RunLog all = run_scenario(sc, {}, {}, RunLog::Rows::kAll);
    const RunLog last = run_scenario(sc, {}, {}, RunLog::Rows::kLast);
    EXPECT_EQ(all.rows(), last.rows());
    EXPECT_EQ(all.summarize(sc.bands).json(), last.summarize(sc.bands).json()) << name;
    EXPECT_THROW(last.write_csv(std::string("/dev/null")), std::logic_error);
    Bands other = sc.bands;
    other.late_after += 1.0;
    EXPECT_THROW(last.summarize(other), std::invalid_argument);
    EXPECT_NO_THROW(all.summarize(other));
  }
}

}  // namespace
}  // namespace uvms
