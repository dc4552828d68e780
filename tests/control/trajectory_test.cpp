// End-tip trajectories: endpoints, monotonic progress, the quintic's rest-to-rest boundary
// conditions, velocity and acceleration against finite differences, the linear law's constant
// speed, and station keeping.
#include "uvms/control/trajectory.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace uvms {
namespace {

TrajectorySettings settings(TrajectorySettings::TimeLaw law, double start = 2.0,
                            double duration = 15.0) {
  TrajectorySettings s;
  s.time_law = law;
  s.start = start;
  s.duration = duration;
  s.displacement = {Vec3(-0.2, -0.5, -0.3), Vec3(0.0, 0.0, 0.0)};
  return s;
}

const std::vector<Vec3> kTips = {Vec3(0.81, 0.45, 0.1), Vec3(0.81, -0.45, 0.1)};

class TimeLaws : public ::testing::TestWithParam<TrajectorySettings::TimeLaw> {};

TEST_P(TimeLaws, EndpointsAndHoldingOutsideTheMotion) {
  const TipTrajectory traj(kTips, settings(GetParam()));
  ASSERT_EQ(traj.narms(), 2);
  for (double t : {-1.0, 0.0, 2.0}) EXPECT_EQ(traj.position(0, t), kTips[0]) << t;
  for (double t : {-1.0, 0.0, 1.999}) {
    EXPECT_EQ(traj.velocity(0, t), Vec3::Zero()) << t;
    EXPECT_EQ(traj.acceleration(0, t), Vec3::Zero()) << t;
  }
  for (double t : {17.0, 20.0, 100.0}) {
    EXPECT_TRUE(traj.position(0, t).isApprox(Vec3(0.61, -0.05, -0.2), 1e-15)) << t;
    EXPECT_EQ(traj.velocity(0, t), Vec3::Zero()) << t;
    EXPECT_EQ(traj.acceleration(0, t), Vec3::Zero()) << t;
  }
  EXPECT_TRUE(traj.target(0).isApprox(Vec3(0.61, -0.05, -0.2), 1e-15));
  // a zero displacement holds the tip still
  for (double t = 0.0; t < 20.0; t += 0.7) EXPECT_EQ(traj.position(1, t), kTips[1]);
}

TEST_P(TimeLaws, ProgressIsMonotonicAlongAStraightLine) {
  const TipTrajectory traj(kTips, settings(GetParam()));
  const Vec3 dir = Vec3(-0.2, -0.5, -0.3).normalized();
  double previous = -1.0;
  for (double t = 0.0; t <= 20.0; t += 0.01) {
    const double s = traj.progress(t);
    EXPECT_GE(s, previous) << t;
    EXPECT_GE(s, 0.0);
    EXPECT_LE(s, 1.0);
    previous = s;
    // on the line through p0 along Δp
    const Vec3 off = traj.position(0, t) - kTips[0];
    EXPECT_LT((off - off.dot(dir) * dir).norm(), 1e-15) << t;
  }
}

TEST_P(TimeLaws, VelocityAndAccelerationAreFiniteDifferences) {
  const TipTrajectory traj(kTips, settings(GetParam()));
  const double h = 1e-5;
  for (double t = 2.1; t < 16.95; t += 0.37) {
    const Vec3 v_fd = (traj.position(0, t + h) - traj.position(0, t - h)) / (2 * h);
    EXPECT_LT((traj.velocity(0, t) - v_fd).norm(), 1e-9) << t;
    const Vec3 a_fd = (traj.velocity(0, t + h) - traj.velocity(0, t - h)) / (2 * h);
    EXPECT_LT((traj.acceleration(0, t) - a_fd).norm(), 1e-8) << t;
  }
}

INSTANTIATE_TEST_SUITE_P(Trajectory, TimeLaws,
                         ::testing::Values(TrajectorySettings::TimeLaw::kQuintic,
                                           TrajectorySettings::TimeLaw::kLinear));

TEST(Trajectory, QuinticStartsAndEndsAtRest) {
  const TipTrajectory traj(kTips, settings(TrajectorySettings::TimeLaw::kQuintic));
  // zero velocity and acceleration at both ends, approached continuously
  for (double t : {2.0, 17.0}) {
    for (double dt : {-1e-6, 1e-6}) {
      EXPECT_LT(traj.velocity(0, t + dt).norm(), 1e-10) << t << " " << dt;
      EXPECT_LT(traj.acceleration(0, t + dt).norm(), 1e-6) << t << " " << dt;
    }
  }
  // half way at mid-time, with the peak speed 15/8 |Δp| / duration
  EXPECT_DOUBLE_EQ(traj.progress(9.5), 0.5);
  EXPECT_NEAR(traj.velocity(0, 9.5).norm(), 15.0 / 8.0 * Vec3(-0.2, -0.5, -0.3).norm() / 15.0,
              1e-15);
  EXPECT_NEAR(traj.acceleration(0, 9.5).norm(), 0.0, 1e-15);
}

TEST(Trajectory, LinearLawHasConstantSpeed) {
  const TipTrajectory traj(kTips, settings(TrajectorySettings::TimeLaw::kLinear));
  const Vec3 v = Vec3(-0.2, -0.5, -0.3) / 15.0;
  for (double t = 2.0; t < 17.0; t += 0.5) {
    EXPECT_TRUE(traj.velocity(0, t).isApprox(v, 1e-14)) << t;
    EXPECT_EQ(traj.acceleration(0, t), Vec3::Zero());
    EXPECT_NEAR(traj.progress(t), (t - 2.0) / 15.0, 1e-15);
  }
}

TEST(Trajectory, RejectsMismatchedSizesAndZeroDuration) {
  EXPECT_THROW(TipTrajectory({kTips[0]}, settings(TrajectorySettings::TimeLaw::kQuintic)),
               std::invalid_argument);
  EXPECT_THROW(TipTrajectory(kTips, settings(TrajectorySettings::TimeLaw::kQuintic, 0.0, 0.0)),
               std::invalid_argument);
}

TEST(Trajectory, StationKeepingHoldsTheInitialPose) {
  const StationKeeping base{Vec3(0.1, -0.2, 0.3), Vec3(0.01, 0.02, 0.5)};
  for (double t : {0.0, 7.5, 40.0}) {
    EXPECT_EQ(base.pose(t).head<3>(), Vec3(0.1, -0.2, 0.3));
    EXPECT_EQ(base.pose(t).tail<3>(), Vec3(0.01, 0.02, 0.5));
    EXPECT_EQ(base.velocity(t), Vec6::Zero());
  }
}

}  // namespace
}  // namespace uvms
