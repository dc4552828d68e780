// The inverse thrust curve (design §2): it inverts the curve outside the dead band's jump, is
// monotone, rounds a demand inside the jump as its mode says, and saturates at the voltage limit.
#include "uvms/control/inverse_thrust.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace uvms {
namespace {

using DeadBand = ControllerSettings::DeadBand;
constexpr DeadBand kModes[] = {DeadBand::kNearest, DeadBand::kZero, DeadBand::kEdge};

// the thrusts at the band's edges: the curve's limits from outside the band
double forward_edge(const ThrustCurve& c) {
  return c.thrust(std::nextafter(c.dead_band, std::numeric_limits<double>::infinity()));
}
double reverse_edge(const ThrustCurve& c) {
  return c.thrust(-std::nextafter(c.dead_band, std::numeric_limits<double>::infinity()));
}

TEST(ThrustToVoltage, DefaultCurveEdgesAreTheDesignsJump) {
  const ThrustCurve curve;
  EXPECT_NEAR(forward_edge(curve), 0.27, 0.005);
  EXPECT_NEAR(reverse_edge(curve), -0.08, 0.005);
}

TEST(ThrustToVoltage, RoundTripsOutsideTheDeadBandJump) {
  // the default curve and one with linear branches (a₂ = 0)
  ThrustCurve linear;
  linear.forward = {0.0, 2.0, -1.0};
  linear.reverse = {0.0, 2.0, 1.0};
  for (const ThrustCurve& curve : {ThrustCurve{}, linear}) {
    const double lo = curve.min_thrust(), hi = curve.max_thrust();
    const double edge_minus = reverse_edge(curve), edge_plus = forward_edge(curve);
    int checked = 0;
    for (int i = 0; i <= 4000; ++i) {
      const double F = lo + (hi - lo) * i / 4000.0;
      if (F > edge_minus && F < edge_plus) continue;
      for (DeadBand mode : kModes) {
        const double v = thrust_to_voltage(curve, F, mode);
        EXPECT_LE(std::abs(v), curve.max_voltage);
        EXPECT_NEAR(curve.thrust(v), F, 1e-12 * std::max(1.0, std::abs(F))) << "F = " << F;
      }
      ++checked;
    }
    EXPECT_GT(checked, 3000);
    // the edges themselves are produced
    EXPECT_DOUBLE_EQ(curve.thrust(thrust_to_voltage(curve, edge_plus, DeadBand::kZero)), edge_plus);
    EXPECT_DOUBLE_EQ(curve.thrust(thrust_to_voltage(curve, edge_minus, DeadBand::kZero)),
                     edge_minus);
  }
}

TEST(ThrustToVoltage, IsMonotone) {
  const ThrustCurve curve;
  for (DeadBand mode : kModes) {
    double previous = -std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 2000; ++i) {
      const double F = -10.0 + 27.0 * i / 2000.0;
      const double v = thrust_to_voltage(curve, F, mode);
      EXPECT_GE(v, previous) << "F = " << F;
      previous = v;
    }
  }
}

TEST(ThrustToVoltage, DeadBandRoundingModes) {
  const ThrustCurve curve;
  const double edge_plus = forward_edge(curve), edge_minus = reverse_edge(curve);
  // a zero demand is zero volts in every mode
  for (DeadBand mode : kModes) EXPECT_EQ(thrust_to_voltage(curve, 0.0, mode), 0.0);

  for (int i = 1; i < 100; ++i) {
    for (const double edge : {edge_plus, edge_minus}) {
      const double F = edge * i / 100.0;  // strictly inside the jump, on the edge's side
      // zero: no thrust
      EXPECT_EQ(thrust_to_voltage(curve, F, DeadBand::kZero), 0.0);
      // edge: the edge thrust on the demand's side, just beyond the band
      const double v_edge = thrust_to_voltage(curve, F, DeadBand::kEdge);
      EXPECT_GT(std::abs(v_edge), curve.dead_band);
      EXPECT_LT(std::abs(v_edge), curve.dead_band + 1e-12);
      EXPECT_DOUBLE_EQ(curve.thrust(v_edge), edge);
      // nearest: whichever of 0 and the edge is nearer the demand
      const double got = curve.thrust(thrust_to_voltage(curve, F, DeadBand::kNearest));
      const double other = got == 0.0 ? edge : 0.0;
      EXPECT_TRUE(got == 0.0 || got == edge);
      EXPECT_LE(std::abs(got - F), std::abs(other - F)) << "F = " << F;
    }
  }
  // the nearest rounding switches half way to the edge
  EXPECT_EQ(thrust_to_voltage(curve, 0.49 * edge_plus, DeadBand::kNearest), 0.0);
  EXPECT_DOUBLE_EQ(curve.thrust(thrust_to_voltage(curve, 0.51 * edge_plus, DeadBand::kNearest)),
                   edge_plus);
  EXPECT_EQ(thrust_to_voltage(curve, 0.49 * edge_minus, DeadBand::kNearest), 0.0);
  EXPECT_DOUBLE_EQ(curve.thrust(thrust_to_voltage(curve, 0.51 * edge_minus, DeadBand::kNearest)),
                   edge_minus);
}

TEST(ThrustToVoltage, SaturatesAtTheVoltageLimit) {
  const ThrustCurve curve;
  for (DeadBand mode : kModes) {
    EXPECT_EQ(thrust_to_voltage(curve, 100.0, mode), 4.0);
    EXPECT_EQ(thrust_to_voltage(curve, -100.0, mode), -4.0);
  }
  EXPECT_NEAR(curve.thrust(thrust_to_voltage(curve, 100.0, DeadBand::kNearest)), 15.98, 0.005);
  EXPECT_NEAR(curve.thrust(thrust_to_voltage(curve, -100.0, DeadBand::kNearest)), -8.85, 0.005);
  EXPECT_TRUE(std::isnan(thrust_to_voltage(curve, std::nan(""), DeadBand::kNearest)));
}

}  // namespace
}  // namespace uvms
